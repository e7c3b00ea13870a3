"""Pictures of a scene run: a contact sheet of its dump-image snapshots, and the movie."""
import pathlib
import re
import shutil
import subprocess

from .materials import ParameterError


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


def snapshot_dump(every, camera, most_springs):
    """The dump image lines of a scene's snapshots: elements coloured by their intact pore
    springs (red: none left, white: most_springs), intact springs drawn as bonds so that
    cracks show as gaps. camera: dump image's view/zoom/size/center keywords."""
    return [f"dump            snapshots all image {every} snapshot.*.png c_springs[1] diameter {camera} "
            "bond atom 0.3 box no 0.0",
            f"dump_modify     snapshots amap 0 {most_springs} ca 0.0 2 min red max white backcolor black"]


def snapshots(folder, pattern=r"snapshot\.(\d+)\.png"):
    """[(step, path)] of the snapshot images in folder, in step order."""
    found = []
    for path in pathlib.Path(folder).iterdir():
        match = re.fullmatch(pattern, path.name)
        if match:
            found.append((int(match.group(1)), path))
    return sorted(found)


def contact_sheet(folder, dt, out, title, columns=4):
    """One PNG with every snapshot, labelled with its time (s)."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    images = snapshots(folder)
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
    fig.savefig(out, dpi=100)
    plt.close(fig)


def crack_map(path, x, y, cause, title):
    """Failed pore springs at their positions: tension cracks blue, shear cracks red."""
    def draw(ax):
        for code, colour, label in ((1, "tab:blue", "tension"), (2, "tab:red", "shear")):
            chosen = cause == code
            ax.plot(x[chosen], y[chosen], ".", ms=3, color=colour, label=f"{label} ({int(chosen.sum())})")
        ax.set_aspect("equal")

    plot(path, draw, "x (m)", "y (m)", title, size=(8, 4.5), legend="markers")


def movie(folder, out, frame_rate=4):
    """An MP4 of the snapshots with ffmpeg (Debian's ffmpeg package)."""
    ffmpeg = shutil.which("ffmpeg")
    if ffmpeg is None:
        raise ParameterError("--movie needs ffmpeg: apt-get install ffmpeg")
    images = snapshots(folder)
    listing = pathlib.Path(folder) / "movie-frames.txt"
    listing.write_text("".join(f"file '{path.name}'\nduration {1.0 / frame_rate}\n" for _, path in images))
    subprocess.run([ffmpeg, "-loglevel", "error", "-y", "-f", "concat", "-i", listing.name, "-vf",
                    "pad=ceil(iw/2)*2:ceil(ih/2)*2", "-pix_fmt", "yuv420p", pathlib.Path(out).name],
                   cwd=folder, check=True)
    listing.unlink()
