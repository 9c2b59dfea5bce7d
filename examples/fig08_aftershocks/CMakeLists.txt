# fig08_aftershocks: writes the figure's CSV files from run directories; fig08_aftershocks.py draws the PNG (docs/figures.md).
gouge_add_figure(fig08_aftershocks)
