"""The study's data (the paper's transcribed tables, the six points, the rig, example inputs).

This folder is the source of truth; the wheel ships it as the package ``sixpoint.study.data``
(``pyproject.toml`` maps it), and code reads it through ``importlib.resources``.
"""
