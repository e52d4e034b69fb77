"""There is an example per method in examples/ (CTest runs each one as python.example.<name>)."""
import pathlib

EXAMPLES = sorted(p for p in (pathlib.Path(__file__).resolve().parents[2] / "examples").glob("*.py")
                  if not p.name.startswith("_"))


def test_there_is_an_example_per_method():
    import particula

    names = {p.stem for p in EXAMPLES}
    for method, _ in particula.methods():
        assert method in names, f"no examples/{method}.py"
