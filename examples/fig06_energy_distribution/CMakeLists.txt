# fig06_energy_distribution: writes the figure's CSV files from run directories; fig06_energy_distribution.py draws the PNG (docs/figures.md).
gouge_add_figure(fig06_energy_distribution)
