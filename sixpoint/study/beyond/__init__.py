"""Past the paper: robust fitting (LO-RANSAC, bundle adjustment) on real tracks, which of
several solutions is the scene's, three views against Sturm's two, self-calibration from six
points, and the order of the image basis."""
