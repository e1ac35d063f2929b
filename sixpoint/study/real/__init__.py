"""Sec. VI-B and VII, the experiments with real images: Table VI like for like (a sequence built
to the paper's numbers), Table VII on public sequences (Oxford VGG: Model House, Merton College
I) and the data's fetch and checks."""
