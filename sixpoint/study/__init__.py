"""sixpoint.study: the reproduction of Quan (1995) -- the paper's rig, its tables and their
readings, the real-data studies, plots, reports and the explorer -- built on the solver library
:mod:`sixpoint`.  Needs the ``study`` extra (pandas, matplotlib, ipywidgets, tqdm); the library
itself needs only numpy and scipy, and never imports this package.
"""
