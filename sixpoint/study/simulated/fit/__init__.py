"""The fits of the rig and of the noise to the printed tables (the appendix, notebook 11).

- :mod:`.forensic`: the rig and one shared noise pattern fitted to Tables I, III and IV, its
  predictions of Tables II and V beside a baseline that needs no fit, and what the printed
  numbers can identify;
- :mod:`.grid`: the rig picked from a grid on Table II and the asterisks;
- :mod:`.variants`: the generator of ``data/rig/variants.json`` from the fits above.

Nothing below reads this package: the readers take the committed rigs through
:func:`sixpoint.study.simulated.rig.load_rigs`.  Only the study's face (``reproduce``, ``summary``)
may read the fits' committed results.
"""
