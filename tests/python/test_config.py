"""include: merging as the tools do: included files first, in order, the file's own keys last."""
from dem2d.config import deep_merge, resolved_yaml


def test_include_order_and_nested_merge(tmp_path):
    (tmp_path / "materials").mkdir()
    (tmp_path / "materials" / "base.yaml").write_text("a: {x: 1, y: 2}\nb: [1, 2]\n")
    (tmp_path / "materials" / "other.yaml").write_text("include: [base.yaml]\na: {y: 3}\nc: 4\n")
    (tmp_path / "main.yaml").write_text("include: [materials/base.yaml, materials/other.yaml]\na: {z: 5}\nb: [9]\n")
    assert resolved_yaml(str(tmp_path / "main.yaml")) == {"a": {"x": 1, "y": 3, "z": 5}, "b": [9], "c": 4}


def test_deep_merge_leaves_its_inputs_alone():
    base = {"a": {"x": 1}}
    out = deep_merge(base, {"a": {"y": 2}, "b": 3})
    assert out == {"a": {"x": 1, "y": 2}, "b": 3} and base == {"a": {"x": 1}}


def test_empty_file(tmp_path):
    (tmp_path / "e.yaml").write_text("")
    assert resolved_yaml(str(tmp_path / "e.yaml")) == {}
