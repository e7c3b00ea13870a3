"""--movie: the snapshots as an animated GIF the project makes itself (Pillow), one frame per
snapshot in step order, each stamped with its time."""
import numpy as np
from PIL import Image

from edemgen.analysis import pictures


def test_the_movie_has_a_frame_per_snapshot_in_step_order(tmp_path):
    # three snapshots of different greys, written out of order
    for step, grey in ((200, 40), (0, 120), (100, 200)):
        Image.fromarray(np.full((60, 80, 3), grey, dtype=np.uint8)).save(tmp_path / f"snapshot.{step}.png")
    pictures.movie(tmp_path, tmp_path / "movie.gif", dt=0.01)
    with Image.open(tmp_path / "movie.gif") as gif:
        assert gif.n_frames == 3
        means = []
        for k in range(3):
            gif.seek(k)
            frame = np.asarray(gif.convert("RGB"), dtype=float)
            means.append(frame[40:, :, 0].mean())    # below the time stamp
            stamp = frame[5:25, 5:80, 0]
            assert stamp.max() > frame[40:, :, 0].max()    # the white time stamp is drawn
    assert np.allclose(means, [120, 200, 40], atol=2)
