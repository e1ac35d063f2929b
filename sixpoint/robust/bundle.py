"""Projective bundle adjustment of three (or more) cameras and n points.

Minimises the reprojection error (px) over all cameras and points by Levenberg-Marquardt with the
analytic Jacobian, the points eliminated from the normal equations one by one (the Schur
complement, as in Triggs et al., *Bundle adjustment -- a modern synthesis*, 2000), so that a step
costs O(n); the robust losses of :func:`scipy.optimize.least_squares` by reweighting.

The projective gauge (15 degrees of freedom) is fixed explicitly: the frame is changed so that
camera 1 is ``[I | 0]`` and held; camera 2 has five entries held (the row of its largest
fourth-column entry and the entry of another row that moves most with the camera's scale:
scale, and the four-parameter family ``H = [[I, 0], [v^T, l]]`` that keeps camera 1 at
``[I | 0]``); camera 3 has its largest entry held (scale); each point has its largest coordinate
held (scale).  Held entries fix the gauge well only near where they were chosen, so the gauge is
chosen afresh at the current estimate every :data:`GAUGE_STEPS` accepted steps and after each
convergence, until a restart no longer lowers the cost (the tests compare the end cost with
SciPy's ``least_squares`` on all entries).  The image coordinates are
normalised first (centroid 0 per view, one common scale, Hartley's conditioning), which leaves
the minima where they are and conditions the steps.
"""

from __future__ import annotations

from dataclasses import dataclass

import numpy as np

from ..epipolar import camera_centre
from .._validation import as_point_stack, as_points
from ..reconstruction import check_cameras, reprojection_errors

__all__ = ["BundleResult", "bundle_adjust"]


@dataclass(frozen=True)
class BundleResult:
    """Refined ``cameras`` (V, 3, 4) and ``points`` (n, 4) (in the gauge frame), the RMS
    reprojection error before and after (px), the optimiser's status message and its number of
    residual evaluations.

    ``evaluations`` depends on rounding (the BLAS kernel, the CPU's SIMD width), so reports print
    :attr:`converged` rather than the count."""

    cameras: np.ndarray
    points: np.ndarray
    rms_before: float
    rms_after: float
    message: str
    evaluations: int = 0

    @property
    def converged(self) -> bool:
        """Whether the adjustment stopped at its convergence test (not at a limit)."""
        return self.message.startswith("converged")


def _gauge_frame(cameras):
    """H with cameras[0] @ H = [I | 0]."""
    first = cameras[0]
    H = np.linalg.inv(np.vstack([first, camera_centre(first)]))
    return H / np.linalg.norm(H)


def _rms(cameras, points, tracks):
    return float(np.sqrt(np.mean(reprojection_errors(cameras, points, tracks) ** 2)))


_LOSSES = {  # rho(z) and rho'(z) of scipy.optimize.least_squares' losses, z = (r / f_scale)^2
    "linear": (lambda z: z, lambda z: np.ones_like(z)),
    "huber": (lambda z: np.where(z <= 1, z, 2 * np.sqrt(z) - 1),
              lambda z: np.where(z <= 1, 1.0, 1 / np.sqrt(np.maximum(z, 1)))),
    "soft_l1": (lambda z: 2 * (np.sqrt(1 + z) - 1), lambda z: 1 / np.sqrt(1 + z)),
    "cauchy": (np.log1p, lambda z: 1 / (1 + z)),
    "arctan": (np.arctan, lambda z: 1 / (1 + z * z)),
}
_FTOL = 1e-10
#: Accepted steps in one gauge before it is chosen afresh: a gauge held by fixed entries
#: becomes singular far from where it was chosen (the free entries stop spanning the
#: reconstructions), and Levenberg-Marquardt then crawls towards that singularity.
GAUGE_STEPS = 3
_REGAUGE = "the gauge is chosen afresh"


def _levenberg_marquardt(linearise, x, loss, f_scale, max_nfev, damping=1e-3, max_steps=None):
    """Minimise ``sum rho(r^2)`` by Levenberg-Marquardt on the normal equations, the points
    eliminated point by point (Schur complement), so each step costs O(n); robust losses by
    reweighting with ``sqrt(rho')``.  Stops after ``max_steps`` accepted steps with the message
    :data:`_REGAUGE`.  Returns ``(x, message, evaluations, cost, damping)``."""
    rho, weight = _LOSSES[loss]

    def cost(r):
        return 0.5 * f_scale ** 2 * float(np.sum(rho((r / f_scale) ** 2)))

    r, jc, jp = linearise(x)
    current, evaluations, growth, steps = cost(r), 1, 2.0, 0
    message = "the maximum number of evaluations is exceeded"
    while evaluations < max_nfev:
        w = np.sqrt(weight((r / f_scale) ** 2))                             # (V, n, 2)
        # the weighted residuals and Jacobians with each point's 2V rows together, so that
        # every product below is a (batched) matrix product
        n = r.shape[1]
        r_w = (r * w).transpose(1, 0, 2).reshape(n, -1)                     # (n, 2V)
        jc_w = (jc * w[..., None]).transpose(1, 0, 2, 3).reshape(n, -1, jc.shape[-1])
        jp_w = (jp * w[..., None]).transpose(1, 0, 2, 3).reshape(n, -1, 3)
        jc_t = jc_w.transpose(0, 2, 1)                                      # (n, n_cam, 2V)
        flat = jc_w.reshape(-1, jc.shape[-1])
        U = flat.T @ flat                                                   # cameras
        W = jc_t @ jp_w                                                     # (n, n_cam, 3)
        Vp = jp_w.transpose(0, 2, 1) @ jp_w                                 # (n, 3, 3)
        g_c = flat.T @ r_w.ravel()
        g_p = (jp_w.transpose(0, 2, 1) @ r_w[..., None])[..., 0]            # (n, 3)
        d_c, d_p = np.diag(U) + 1e-12, np.einsum("nii->ni", Vp) + 1e-12    # Marquardt's scaling
        while evaluations < max_nfev:
            # (J^T J + damping D) step = -J^T r, the points eliminated (Schur complement)
            try:
                V_inv = np.linalg.inv(Vp + damping * d_p[..., None] * np.eye(3))
                WV = W @ V_inv                                              # (n, n_cam, 3)
                WV_flat = WV.transpose(1, 0, 2).reshape(len(U), -1)         # (n_cam, 3n)
                S = (U + damping * np.diag(d_c)
                     - WV_flat @ W.transpose(1, 0, 2).reshape(len(U), -1).T)
                step_c = np.linalg.solve(S, -(g_c - WV_flat @ g_p.ravel()))
            except np.linalg.LinAlgError:                                   # too little damping
                damping, growth = damping * growth, growth * 2
                if damping > 1e16:
                    return (x, "the damped normal equations stay singular", evaluations,
                            current, damping)
                continue
            step_p = -(V_inv @ (g_p + (step_c @ W))[..., None])[..., 0]
            predicted = 0.5 * (damping * (d_c @ step_c ** 2 + np.sum(d_p * step_p ** 2))
                               - g_c @ step_c - np.sum(g_p * step_p))
            candidate = x + np.concatenate([step_c, step_p.ravel()])
            r_new, jc_new, jp_new = linearise(candidate)
            evaluations += 1
            new = cost(r_new) if np.all(np.isfinite(r_new)) else np.inf
            gain = (current - new) / predicted if predicted > 0 else -1.0
            if gain > 0:              # Nielsen's update of the damping (Madsen et al. 2004)
                damping = max(damping * max(1 / 3, 1 - (2 * gain - 1) ** 3), 1e-12)
                growth = 2.0
                break
            damping, growth = damping * growth, growth * 2
            if damping > 1e16:
                return x, "no step lowers the cost", evaluations, current, damping
        else:
            break
        # as SciPy's ftol: a small change counts only after a step the model predicted well
        converged = current - new <= _FTOL * current and gain > 0.25
        x, r, jc, jp, current = candidate, r_new, jc_new, jp_new, new
        steps += 1
        if converged:
            message = f"converged: the cost changes by less than {_FTOL:g} of itself"
            break
        if max_steps is not None and steps >= max_steps:
            message = _REGAUGE
            break
    return x, message, evaluations, current, damping


def bundle_adjust(cameras, points, tracks, loss="linear", f_scale=1.0,
                  max_nfev=2000) -> BundleResult:
    """Refine cameras and points on the reprojection error.

    Parameters
    ----------
    cameras : array_like, shape (V, 3, 4), V >= 2
    points : array_like, shape (n, 4)
        Homogeneous points, e.g. from :func:`sixpoint.reconstruct`.
    tracks : array_like, shape (V, n, 2)
        Their pixels.
    loss : {"linear", "huber", "soft_l1", "cauchy", "arctan"}
        The loss of each residual, as in :func:`scipy.optimize.least_squares`.
    f_scale : float
        Inlier scale of the robust loss (px).
    max_nfev : int
        At most this many residual evaluations.

    Returns
    -------
    BundleResult

    Raises
    ------
    ValueError
        Shapes that disagree (V cameras, n points, V views of n tracks), a rank-deficient
        camera, NaN or infinity, a track at infinity, an unknown ``loss``, ``f_scale`` not
        positive, or ``max_nfev`` not a positive integer.
    TypeError
        Non-numeric input.

    Examples
    --------
    >>> import numpy as np
    >>> from sixpoint.robust import ransac_three_views
    >>> from sixpoint.simulation import random_problem
    >>> problem = random_problem(rng=3, n_points=30)
    >>> tracks = problem.views + np.random.default_rng(0).uniform(-1, 1, problem.views.shape)
    >>> found = ransac_three_views(tracks, threshold=3.0, rng=0)
    >>> result = bundle_adjust(found.cameras, found.points, tracks)
    >>> bool(result.rms_after < result.rms_before)
    True
    """
    cameras = check_cameras(cameras, views=2)
    points = as_points(points, "points", (3, 4))
    tracks = as_point_stack(tracks, "tracks", (2, 3), count=len(points), views=len(cameras))
    if np.any(np.abs(tracks[..., 2]) <= 1e-12 * np.abs(tracks).max(axis=-1)):
        raise ValueError("`tracks` contains a point at infinity")
    tracks = tracks[..., :2] / tracks[..., 2:]
    if not (np.isfinite(f_scale) and f_scale > 0):
        raise ValueError(f"`f_scale` must be a positive number, got {f_scale!r}")
    if loss not in _LOSSES:
        raise ValueError(f"`loss` must be one of {sorted(_LOSSES)}, got {loss!r}")
    if not (isinstance(max_nfev, (int, np.integer)) and max_nfev >= 1):
        raise ValueError(f"`max_nfev` must be a positive integer, got {max_nfev!r}")
    rms_before = _rms(cameras, points, tracks)
    V = len(tracks)
    # normalised image coordinates (Hartley): centroid 0 per view, one common scale, so that
    # the cost is the pixel cost times scale^2 and has the same minima
    centre = tracks.mean(axis=1)                                            # (V, 2)
    scale = np.sqrt(2) / np.mean(np.linalg.norm(tracks - centre[:, None], axis=-1))
    similarity = np.zeros((V, 3, 3))
    similarity[:, 0, 0] = similarity[:, 1, 1] = scale
    similarity[:, :2, 2] = -scale * centre
    similarity[:, 2, 2] = 1.0
    normalised = scale * (tracks - centre[:, None])
    cameras = similarity @ cameras
    # the gauge is chosen afresh every GAUGE_STEPS accepted steps and after each convergence,
    # until a restart no longer lowers the cost
    evaluations, previous, converged, damping = 0, np.inf, None, 1e-3
    while evaluations < max_nfev:
        cameras, points, message, used, cost, damping = _adjust_in_gauge(
            cameras, points, normalised, loss, f_scale * scale, max_nfev - evaluations, damping)
        evaluations += used
        if message == _REGAUGE:
            continue
        if converged and previous - cost <= _FTOL * cost:   # the restart gained nothing
            message = converged
            break
        if not message.startswith("converged"):
            break
        previous, converged = cost, message
    cameras = np.linalg.solve(similarity, cameras)
    cameras /= np.linalg.norm(cameras, axis=(1, 2), keepdims=True)
    return BundleResult(cameras, points, rms_before, _rms(cameras, points, tracks), message,
                        evaluations)


def _adjust_in_gauge(cameras, points, tracks, loss, f_scale, max_nfev, damping):
    """One Levenberg-Marquardt run in the gauge chosen at (cameras, points); returns the refined
    cameras and points (unit norm), the message, the evaluations and the final cost."""
    V, n = tracks.shape[:2]
    H = _gauge_frame(cameras)
    cams = cameras @ H
    cams = cams / np.linalg.norm(cams, axis=(1, 2), keepdims=True)
    pts = points @ np.linalg.inv(H).T
    pts = pts / np.linalg.norm(pts, axis=1, keepdims=True)
    # which entries are free
    free_cam = np.ones((V, 3, 4), bool)
    free_cam[0] = False
    row = int(np.argmax(np.abs(cams[1, :, 3])))
    free_cam[1, row, :] = False
    # the fifth held entry fixes camera 2's scale: with the row held, entry (o, j) moves with
    # the scale by A_oj - a_o A_rj / a_r (P2 = [A | a]); the entry that moves most is held
    A, a = cams[1, :, :3], cams[1, :, 3]
    sensitivity = np.abs(A - np.outer(a, A[row]) / a[row])
    sensitivity[row] = -1
    free_cam[1][np.unravel_index(np.argmax(sensitivity), (3, 3))] = False
    if V > 2:
        for v in range(2, V):
            free_cam[v].flat[np.argmax(np.abs(cams[v]))] = False
    held_point = np.argmax(np.abs(pts), axis=1)
    free_pt = np.ones((n, 4), bool)
    free_pt[np.arange(n), held_point] = False
    n_cam = int(free_cam.sum())

    def unpack(x):
        c = cams.copy()
        c[free_cam] = x[:n_cam]
        p = pts.copy()
        p[free_pt] = x[n_cam:]
        return c, p

    cam_columns = np.full((V, 3, 4), -1)
    cam_columns[free_cam] = np.arange(n_cam)

    def linearise(x):
        """Residuals (V, n, 2) and their Jacobian: camera part (V, n, 2, n_cam), point part
        (V, n, 2, 3) for each point's three free coordinates."""
        c, p = unpack(x)
        y = np.einsum("vij,nj->vni", c, p)                                  # (V, n, 3)
        image = y[..., :2] / y[..., 2:]
        scaled = p[None] / y[..., 2:]                                       # X / y3
        by_camera = np.zeros((V, n, 2, 3, 4))                              # d(u, w) / d P_v
        for r in range(2):
            by_camera[:, :, r, r] = scaled
            by_camera[:, :, r, 2] = -image[..., r, None] * scaled
        camera_part = np.zeros((V, n, 2, n_cam))
        for v in range(V):
            camera_part[v][..., cam_columns[v][free_cam[v]]] = by_camera[v][..., free_cam[v]]
        by_point = (c[:, None, :2] - image[..., None] * c[:, None, 2:3]) / y[..., 2:, None]
        point_part = np.take_along_axis(by_point, free_index[None, :, None, :], axis=-1)
        return image - tracks, camera_part, point_part

    free_index = np.array([np.flatnonzero(row) for row in free_pt])       # (n, 3)
    x = np.concatenate([cams[free_cam], pts[free_pt]])
    x, message, evaluations, cost, damping = _levenberg_marquardt(
        linearise, x, loss, f_scale, max_nfev, damping, GAUGE_STEPS)
    c, p = unpack(x)
    refined_cams = c @ np.linalg.inv(H)
    refined_pts = p @ H.T
    refined_cams /= np.linalg.norm(refined_cams, axis=(1, 2), keepdims=True)
    refined_pts /= np.linalg.norm(refined_pts, axis=1, keepdims=True)
    return refined_cams, refined_pts, message, evaluations, cost, damping
