# fig09_time_series: writes the figure's CSV files from run directories; fig09_time_series.py draws the PNG (docs/figures.md).
gouge_add_figure(fig09_time_series)
