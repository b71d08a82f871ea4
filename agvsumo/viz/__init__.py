"""Pictures from layouts and run files: the layout drawing, bottleneck heatmaps, animations
and plots of batch results."""
