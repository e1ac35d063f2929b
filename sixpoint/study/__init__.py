"""sixpoint.study: the reproduction of Quan (1995), built on the solver library :mod:`sixpoint`.
Its sub-packages follow the paper's sections.

- at the ground, what every sub-package takes: :mod:`.paper_tables` (the paper's six points,
  triplets, levels, printed Tables I-VII and the facts they state about the rig),
  :mod:`.closest` (the paper's choice among several solutions), :mod:`.report` (the notebooks'
  helpers);
- :mod:`.simulated`: Sec. VI-A, Tables I-V: the rig, the crossed search of the noise protocol,
  the claims; the fits to the printed tables in :mod:`.simulated.fit` (the appendix);
- :mod:`.real`: Sec. VI-B and VII, Table VI like for like and Table VII on public sequences;
- :mod:`.beyond`: past the paper (robust fitting, two views, self-calibration, basis order);
- :mod:`.explorer`: the interactive explorer and its browser harness;
- on top, the study's face: :mod:`.reproduce` and :mod:`.commands` (``python -m sixpoint
  reproduce``).

A sub-package imports only the ones listed before it (``tests/test_layers.py`` checks it).
Needs the ``study`` extra (pandas, matplotlib, ipywidgets, tqdm); the library itself needs only numpy and
scipy, and never imports this package.
"""
