"""Pictures of a scene run: plots, a contact sheet of its dump-image snapshots, crack maps, the
movie (an animated GIF)."""
import pathlib
import re

from ..edem_outputs import cause_code
from ..errors import ParameterError


def plot(path, draw, xlabel, ylabel, title, size=(7, 4), legend=True):
    """One matplotlib figure: draw(ax) draws the data, the rest is the frame around it."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    fig, ax = plt.subplots(figsize=size)
    draw(ax)
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    if legend:
        ax.legend(fontsize=8, markerscale=4 if legend == "markers" else 1)
    fig.tight_layout()
    fig.savefig(path, dpi=110)
    plt.close(fig)


def snapshot_images(folder, pattern=r"snapshot\.(\d+)\.png"):
    """[(step, path)] of the snapshot images in folder, in step order."""
    found = []
    for path in pathlib.Path(folder).iterdir():
        match = re.fullmatch(pattern, path.name)
        if match:
            found.append((int(match.group(1)), path))
    return sorted(found)


def contact_sheet(folder, dt, out, title, columns=4, every=1, dpi=100):
    """One PNG with every snapshot (every `every`-th one), labelled with its time (s)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    images = snapshot_images(folder)[::every]
    if not images:
        raise ParameterError(f"no snapshot.*.png in {folder}")
    rows = -(-len(images) // columns)
    height, width = plt.imread(images[0][1]).shape[:2]
    panel = 3.2    # inches per snapshot across
    fig, axes = plt.subplots(rows, columns, figsize=(panel * columns, (panel * height / width + 0.35) * rows),
                             squeeze=False)
    for ax in axes.ravel():
        ax.axis("off")
    for ax, (step, path) in zip(axes.ravel(), images):
        ax.imshow(plt.imread(path))
        ax.set_title(f"t = {step * dt:.2f} s", fontsize=9)
    fig.suptitle(title)
    fig.tight_layout()
    fig.savefig(out, dpi=dpi)
    plt.close(fig)


CAUSE_COLOURS = {"tension": "tab:blue", "shear": "tab:red", "separation": "tab:gray", "crushing": "tab:orange"}


def crack_map(path, x, y, cause, title, causes=("tension", "shear")):
    """Failed pore springs at their positions (failure log: x, y, cause), one colour per cause
    (edem_outputs.CAUSES) of `causes`: tension cracks blue, shear cracks red."""
    def draw(ax):
        for label in causes:
            chosen = cause == cause_code(label)
            ax.plot(x[chosen], y[chosen], ".", ms=3, color=CAUSE_COLOURS[label], label=f"{label} ({int(chosen.sum())})")
        ax.set_aspect("equal")

    plot(path, draw, "x (m)", "y (m)", title, size=(8, 4.5), legend="markers")


def movie(folder, out, dt, frame_rate=4):
    """An animated GIF of the snapshots (Pillow, which Debian's matplotlib brings), each frame
    stamped with its time (s); it loops."""
    from PIL import Image, ImageDraw

    images = snapshot_images(folder)
    if not images:
        raise ParameterError(f"no snapshot.*.png in {folder}")
    frames = []
    for step, path in images:
        with Image.open(path) as image:
            frame = image.convert("RGB")
        ImageDraw.Draw(frame).text((10, 10), f"t = {step * dt:.2f} s", fill=(255, 255, 255))
        frames.append(frame.quantize(colors=255))
    frames[0].save(out, save_all=True, append_images=frames[1:], duration=round(1000 / frame_rate), loop=0)
