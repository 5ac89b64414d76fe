"""A YAML config as the tools read it: its `include: [a.yaml, ...]` files merged first, in order,
then the file's own keys on top (a nested mapping is merged key by key, anything else replaced).
Include paths resolve against the including file's folder (README, "Configurations").
Needs PyYAML (Debian's python3-yaml).
"""
import os

import yaml


def deep_merge(base, over):
    """A copy of mapping `base` with `over` merged into it (over wins; mappings merge recursively)."""
    out = dict(base)
    for k, v in over.items():
        out[k] = deep_merge(out[k], v) if isinstance(v, dict) and isinstance(out.get(k), dict) else v
    return out


def resolved_yaml(path):
    """The config at `path` with its include: files merged (the file's own keys win)."""
    with open(path, encoding="utf-8") as f:
        doc = yaml.safe_load(f) or {}
    base = {}
    for inc in doc.pop("include", []) or []:
        base = deep_merge(base, resolved_yaml(os.path.join(os.path.dirname(path), inc)))
    return deep_merge(base, doc)
