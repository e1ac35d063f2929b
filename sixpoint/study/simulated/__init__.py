"""Sec. VI-A, the experiment with simulated images: Tables I-V.

- :mod:`.rig`: the nine-view rig of the text, and every labelled rig read from ``data/rig/``;
- :mod:`.experiments`: Tables I-V regenerated under the paper's protocol;
- :mod:`.noise_readings` and :mod:`.protocol`: the readings of the noise protocol the text
  allows, and the crossed search of which ones the printed tables rule out;
- :mod:`.claims`: the claims of Sec. VI-A judged on the readings not ruled out;
- :mod:`.plots`: the figures.

The fits of the rig and the noise to the printed tables sit below, in :mod:`.fit` (the appendix,
notebook 11); nothing here imports them.
"""
