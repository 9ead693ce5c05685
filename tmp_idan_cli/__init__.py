"""tmp-idan: task-motion planning with iteratively deepened AND/OR graph networks."""

__version__ = "0.1.0"
