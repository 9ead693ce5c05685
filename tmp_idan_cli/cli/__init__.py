"""CLI layer: click commands, rendering and the one error boundary."""
