# fig12_stiffness: writes the figure's CSV files from run directories; fig12_stiffness.py draws the PNG (docs/figures.md).
gouge_add_figure(fig12_stiffness)
