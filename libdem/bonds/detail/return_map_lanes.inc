// The return mapping of interface_law.hpp in the lanes of one SIMD width:
// included by return_map_lanes.hpp once per width, with DEM_LANES_SET (the
// lane set of simd_lanes.hpp), DEM_LANES_FN (its function attributes) and
// DEM_LANES_NAME (the function's name) defined. No include guard, on purpose.

DEM_LANES_FN LaneReturn<DEM_LANES_SET> DEM_LANES_NAME(const SofteningReturn& P, DEM_LANES_SET::V sigma_n0,
                                                       DEM_LANES_SET::V sigma_t0, DEM_LANES_SET::V kappa0,
                                                       DEM_LANES_SET::V sn_tr, DEM_LANES_SET::V st_tr) {
  using L = DEM_LANES_SET;
  using V = L::V;
  using M = L::M;
  const V zero = L::broadcast(0.0), one = L::broadcast(1.0), tol = L::broadcast(P.tol),
          minus_tol = L::broadcast(-P.tol);
  const M every = L::all(true);
  const detail::Moduli& m = P.m;
  const V tau = L::abs(st_tr);
  const V sign_t = L::blend(L::le(zero, st_tr), one, -one); // st ≥ 0 ? 1 : −1
  // Eq. (12), as yield_tension and yield_shear.
  const V soft = one - kappa0;
  const V f1 = sn_tr + tau * P.tan_gamma - soft * P.sigma_n_max;
  const V f2 = sn_tr * P.tan_phi + tau - soft * P.sigma_t_max;
  const M f1_le = L::le(f1, zero), f2_le = L::le(f2, zero);
  const M f1_gt = L::lt(zero, f1), f2_gt = L::lt(zero, f2);
  const M elastic = L::both(f1_le, f2_le);
  const M tension_trial = L::both(f1_gt, f2_le), shear_trial = L::both(f2_gt, f1_le);
  // The three candidate sets, with the admissibility of tension_set,
  // shear_set and corner_set.
  const V l1_t = f1 / m.A11;
  const M ok_t = L::both(L::all(P.tension_solvable), L::both(L::le(zero, l1_t), L::le(f2 - m.A21 * l1_t, tol)));
  const V l2_s = f2 / m.A22;
  const M ok_s = L::both(L::both(L::all(P.shear_solvable), L::le(zero, l2_s)),
                         L::both(L::le(f1 - m.A12 * l2_s, tol), L::le(minus_tol, tau - P.K_t * l2_s)));
  const V l1_c = (f1 * m.A22 - m.A12 * f2) / P.det;
  const V l2_c = (m.A11 * f2 - m.A21 * f1) / P.det;
  const M ok_c = L::both(L::both(L::all(P.corner_solvable), L::le(zero, l1_c)),
                         L::both(L::le(zero, l2_c), L::le(minus_tol, tau - P.K_t * l2_c)));
  // solve_active_set's order: tension, corner, shear for a tensile trial
  // state; shear, corner, tension for a shear one; else corner, tension, shear.
  //   pick_t = ok_t ∧ (tensile ∨ ¬ok_c ∧ ¬(shear ∧ ok_s)),  pick_s = ok_s ∧ (shear ∨ ¬ok_c ∧ ¬ok_t),
  //   pick_c = ok_c ∧ ¬pick_t ∧ ¬pick_s.
  const M pick_t =
      L::both(ok_t, L::either(tension_trial, L::and_not(ok_c, L::and_not(L::both(shear_trial, ok_s), every))));
  const M pick_s = L::both(ok_s, L::either(shear_trial, L::and_not(L::either(ok_c, ok_t), every)));
  const M pick_c = L::and_not(L::either(pick_t, pick_s), ok_c);
  const V l1 = L::blend(pick_t, l1_t, L::zero_unless(pick_c, l1_c)); // 0 for shear
  const V l2 = L::blend(pick_s, l2_s, L::zero_unless(pick_c, l2_c)); // 0 for tension
  const V dk_n = m.a * l1, dk_t = m.b * l2;
  const V kappa = kappa0 + dk_n + dk_t;
  // Handed on: κ0 ≥ 1 (or NaN), no admissible set, κ passing 1.
  const M decided =
      L::both(L::either(L::either(pick_t, pick_s), pick_c), L::both(L::lt(kappa0, one), L::le(kappa, one)));
  const M fallback = L::and_not(L::either(elastic, decided), every);
  // Plastic corrector with the flow rule (11), as return_map.
  const V dup_n = l1 + P.tan_psi * l2;
  const V dup_t = sign_t * l2;
  const V sigma_n = sn_tr - P.K_n * dup_n;
  const V tau_end = tau - P.K_t * l2;
  const V sigma_t = sign_t * L::blend(L::lt(tau_end, zero), zero, tau_end); // std::max(·, 0)
  const V dissipated = 0.5 * ((sigma_n0 + sigma_n) * dup_n + (sigma_t0 + sigma_t) * dup_t);
  LaneReturn<L> out;
  out.sigma_n = L::blend(elastic, sn_tr, sigma_n);
  out.sigma_t = L::blend(elastic, st_tr, sigma_t);
  out.kappa = L::blend(elastic, kappa0, kappa); // κ ≤ 1 in the lanes not handed on: min(κ, 1) = κ
  out.dk_n = L::zero_where(elastic, dk_n);
  out.dk_t = L::zero_where(elastic, dk_t);
  out.dissipated = L::zero_where(elastic, dissipated);
  out.fallback = L::bits(fallback);
  const M plastic = L::and_not(elastic, decided);
  out.tension = L::bits(L::both(plastic, pick_t));
  out.shear = L::bits(L::both(plastic, pick_s));
  out.corner = L::bits(L::both(plastic, pick_c));
  return out;
}

#undef DEM_LANES_SET
#undef DEM_LANES_FN
#undef DEM_LANES_NAME
