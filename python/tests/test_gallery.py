"""docs/gallery.md shows every built-in case's figure: one row and one small thumbnail each
(scripts/plot_thumbnails makes them)."""
import pathlib
import struct

import particula

DOCS = pathlib.Path(__file__).resolve().parents[2] / "docs"


def png_size(path):
    with open(path, "rb") as f:
        head = f.read(24)
    assert head[:8] == b"\x89PNG\r\n\x1a\n", path
    return struct.unpack(">II", head[16:24])


def test_every_built_in_case_has_a_row_and_a_thumbnail():
    text = (DOCS / "gallery.md").read_text()
    for case in particula.cases():
        assert f"| `{case}` |" in text, f"docs/gallery.md has no row for {case}"
        assert f"(thumbnails/{case}.png)" in text, case
        thumb = DOCS / "thumbnails" / f"{case}.png"
        assert thumb.is_file(), f"no {thumb}: run scripts/plot_thumbnails {case}"
        width, _ = png_size(thumb)
        assert width <= 480 and thumb.stat().st_size < 64 * 1024, thumb  # small: the repo stays so
