# fig05_avalanche: writes the figure's CSV files from run directories; fig05_avalanche.py draws the PNG (docs/figures.md).
gouge_add_figure(fig05_avalanche)
