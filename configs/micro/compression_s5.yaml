# Paper §5.2 compression ensemble, sample 5 of 7: 75 × 75 cm², 5501 particles,
# 46 macro particles, aggregate area fraction 0.525 (paper: 2896 aggregate /
# 2605 matrix particles). As in the paper (§5.2.1: "the only difference ... is the
# starting number of the random number generator for the generation of the
# underlying particle mesh") the seven samples share one overlay (seed 1: the same
# macro particles, scale and rotations) and differ only in the mesh seed.
# Mesh: dem-mesh --config configs/mesh/plate_75x75.yaml --set seeds.random_seed=5 --set output.file=../../out/mesh/plate_75x75_s5.vtp
# Run:  dem-microstructure --config configs/micro/compression_s5.yaml
input:
  mesh: ../../out/mesh/plate_75x75_s5.vtp
output:
  mesh: ../../out/micro/compression_s5.vtp
  summary: ../../out/micro/compression_s5.summary.yaml
seed: 1              # the overlay's seed, the same for all seven samples
method: overlay
inside_test: majority
aggregate_pairs: interface
target_fraction: 0.525
overlay:
  macro_count: 46
  lloyd_iterations: 2
  max_rotation: 180    # deg
  scale_scatter: 0.0
