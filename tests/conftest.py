"""Test-suite root: puts ``tests/`` on the import path so every folder shares ``golden_files``."""
