# A config fragment that gives a key twice (included by
# bad_configs/dem-solve.duplicate_key_included.yaml).
contact:
  friction: 0.5
  friction: 0.0
