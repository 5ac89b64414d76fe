// Pass 2 of the yielded-bond update for a law that softens (not brittle),
// in the lanes of one SIMD width: the points c0 … c1 − 1 whose bit is set in
// `violating` (bit k − c0) take the return mapping, one register of points at
// a time through DEM_LANES_RETURN (the moduli once per bond and chunk, the
// three candidate sets without branches: ≈ 99 % of the returns before the
// peak); a lane it hands on goes through return_map (hand_on). A register
// with one violating point is returned whole: the elastic lanes give their
// trial state and exact zeros. The shares of Δκ and the plastic work are
// added point after point, as the scalar path does, in registers, so every
// point and every sum has return_map's bits. Stops before the last
// k_end … c1 − 1 points that do not fill a register (the caller takes them).
//
// Included by interface_yielding.cpp once per width, with DEM_LANES_SET,
// DEM_LANES_FN, DEM_LANES_RETURN (the lane return map) and DEM_LANES_NAME
// defined. No include guard, on purpose.

DEM_LANES_FN double DEM_LANES_NAME(const InterfaceLaw& L, double* sn, double* st, double* ka,
                                   const double* sn_start, const double* st_start, std::size_t c0, std::size_t c1,
                                   std::uint32_t violating, double& share_n, double& share_t, bool& softened,
                                   std::size_t& k_end) {
  using S = DEM_LANES_SET;
  constexpr unsigned width = S::width;
  constexpr std::uint32_t lanes = (1u << width) - 1u;
  const SofteningReturn P = softening_return(L);
  const S::V one = S::broadcast(1.0);
  double sh_n = share_n, sh_t = share_t; // locals: the history stores could alias the caller's
  double work = 0.0;
  S::M reached_one = S::all(false); // lanes with κ0 < 1 and κ = 1 after the return
  std::size_t k = c0;
  for (; k + (width - 1) < c1; k += width) {
    if (((violating >> (k - c0)) & lanes) == 0) continue;
    // The trial pass stored σ^tr and σ0 two points at a time (load_split).
    const S::V snt = S::load_split(sn + k), stt = S::load_split(st + k), kappa0 = S::load(ka + k);
    const S::V sn0 = S::load_split(sn_start + (k - c0)), st0 = S::load_split(st_start + (k - c0));
    auto r = DEM_LANES_RETURN(P, sn0, st0, kappa0, snt, stt);
    if (r.fallback != 0) hand_on(L, r, width, sn0, st0, kappa0, snt, stt);
    S::store(sn + k, r.sigma_n);
    S::store(st + k, r.sigma_t);
    S::store(ka + k, r.kappa);
    for (unsigned j = 0; j < width; ++j) {
      sh_n += r.dk_n[j];
      sh_t += r.dk_t[j];
      work += r.dissipated[j];
    }
    reached_one = S::either(reached_one, S::both(S::le(one, r.kappa), S::lt(kappa0, one)));
  }
  share_n = sh_n;
  share_t = sh_t;
  softened = softened || S::bits(reached_one) != 0;
  k_end = k;
  return work;
}

#undef DEM_LANES_SET
#undef DEM_LANES_FN
#undef DEM_LANES_RETURN
#undef DEM_LANES_NAME
