"""Sec. VI-A, the experiment with simulated images: the nine-view rig (its first guess, the rigs
fitted to the printed tables), Tables I-V under the paper's protocol and its readings, the crossed
search of the noise protocol, the forensic fit, and the claims of Sec. VI-A judged."""
