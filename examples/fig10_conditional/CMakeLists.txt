# fig10_conditional: writes the figure's CSV files from run directories; fig10_conditional.py draws the PNG (docs/figures.md).
gouge_add_figure(fig10_conditional)
