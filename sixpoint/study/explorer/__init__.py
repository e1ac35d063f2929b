"""The interactive explorer of notebook 06 (:mod:`.app`), its latency benchmark
(``python -m sixpoint.study.explorer.benchmark``) and the headless-browser harness both use
(:mod:`.browser`)."""

from .app import ExplorerFigure, explore, summary, widget

__all__ = ["ExplorerFigure", "explore", "summary", "widget"]
