"""An animation of one run: the shell over the hole and the indenter, with the force curve beside it, the
slip events marked as they happen.  What people share, and what makes a mode obvious at a glance.

``movie_frames`` renders the frames as RGB arrays; writing them (a GIF, with Pillow) is
``io.files.save_gif``'s.  The static part of the figure (axes, ticks, obstacles) is drawn once and each frame
draws only what moves (blitting on the Agg canvas): 120 frames in about 2 s, where matplotlib's animation
writer drew the whole figure three times a frame (33 s).  Lengths in R, forces in B/R².
"""

from __future__ import annotations

import numpy as np

from ..scenario import Scene, Slab
from .run import draw_fixed_obstacles

#: The most frames of a movie: a run's records are sampled evenly down to this (a GIF of 120 frames at 15 per
#: second is eight seconds, about 1-2 MB).
MAX_FRAMES = 120
#: Frames per second of the written movie.
FPS = 15


def frame_records(count: int, frames: int = MAX_FRAMES) -> np.ndarray:
    """Which of ``count`` records the movie shows: evenly spread, the first and the last included."""
    if count <= frames:
        return np.arange(count)
    return np.unique(np.linspace(0, count - 1, frames).round().astype(int))


def movie_frames(result, scene: Scene, *, frames: int = MAX_FRAMES, title: str = "", dpi: int = 100) -> list[np.ndarray]:
    """The run's frames, (height, width, 3) uint8 each: left, the shell (its recorded vertices) over the fixed
    obstacles with the indenter's face at each ε; right, F(ε) drawn up to the frame, each slip marked when it
    happens."""
    from matplotlib.backends.backend_agg import FigureCanvasAgg
    from matplotlib.figure import Figure

    curve = result.curve
    eps, force, vertices = np.asarray(curve.eps), np.asarray(curve.force), np.asarray(curve.vertices)
    if len(eps) == 0:
        return []
    picks = frame_records(len(eps), frames)
    fig = Figure(figsize=(9.0, 4.2), dpi=dpi, layout="constrained")
    canvas = FigureCanvasAgg(fig)
    shell_ax, force_ax = fig.add_subplot(1, 2, 1), fig.add_subplot(1, 2, 2)
    draw_fixed_obstacles(shell_ax, scene)
    reach = float(np.nanmax(np.abs(vertices[..., 0]))) + 0.2
    shell_ax.set_xlim(-reach, reach)
    shell_ax.set_ylim(float(np.nanmin(vertices[..., 1])) - 0.1, float(np.nanmax(vertices[..., 1])) + 0.15)
    shell_ax.set_aspect("equal")
    shell_ax.set_xlabel("x / R")
    shell_ax.set_ylabel("y / R")
    faces = sorted({p.face for p in scene.moving if isinstance(p, Slab)})
    finite = np.isfinite(force)
    top = max(float(np.max(force[finite])) if finite.any() else 1.0, 1e-9) * 1.15
    force_ax.set_xlim(0, max(float(eps[-1]), 1e-3))
    force_ax.set_ylim(min(0.0, float(np.min(force[finite]))) if finite.any() else 0.0, top)
    force_ax.set_xlabel(r"$\varepsilon=\Delta_y/R$")
    force_ax.set_ylabel(r"$F_y R^2/B$")
    force_ax.plot([], [], "x", color="tab:red", markersize=8, mew=2, label="a slip")
    force_ax.legend(loc="lower right", fontsize=8, frameon=False)
    fig.suptitle(title, fontsize=10)
    # what moves: animated artists, left out of the background and drawn over it frame by frame
    shell, = shell_ax.plot([], [], color="tab:blue", linewidth=2.2, zorder=2, animated=True)
    indenter = [shell_ax.plot([-reach, reach], [face] * 2, color="0.3", linewidth=2.0, zorder=2, animated=True)[0]
                for face in faces]
    stamp = shell_ax.text(0.02, 0.97, "", transform=shell_ax.transAxes, va="top", fontsize=9, animated=True)
    drawn, = force_ax.plot([], [], color="k", linewidth=1.6, animated=True)
    now, = force_ax.plot([], [], "o", color="tab:blue", markersize=6, animated=True)
    slip_marks, = force_ax.plot([], [], "x", color="tab:red", markersize=8, mew=2, animated=True)
    moving = (shell, *indenter, stamp, drawn, now, slip_marks)
    slips = [(e.eps, e.contact, e.direction) for e in result.events]
    canvas.draw()                       # lays the figure out and draws the static part, once
    fig.set_layout_engine("none")       # frozen: the layout is not solved again for every frame
    background = canvas.copy_from_bbox(fig.bbox)
    images = []
    for k in picks:
        shell.set_data(vertices[k, :, 0], vertices[k, :, 1])
        for line, face in zip(indenter, faces):
            line.set_ydata([face - eps[k]] * 2)
        drawn.set_data(eps[:k + 1], force[:k + 1])
        now.set_data([eps[k]], [force[k]])
        happened = [e for e, *_ in slips if e <= eps[k]]
        slip_marks.set_data(happened, np.interp(happened, eps, force) if happened else [])
        last = [f"{c} {d}" for e, c, d in slips if e <= eps[k]]
        stamp.set_text(rf"$\varepsilon$ = {eps[k]:.3f}" + (f"; last slip: {last[-1]}" if last else ""))
        canvas.restore_region(background)
        for artist in moving:
            fig.draw_artist(artist)
        images.append(np.asarray(canvas.buffer_rgba())[..., :3].copy())
    return images
