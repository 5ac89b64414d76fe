#include "libdem/solver/contact_geometry.hpp"

#include "libdem/geometry/polygon.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace dem {
namespace {

// Distance of a point inside convex polygon `poly` to its boundary: the
// smallest distance to the lines of its edges.
double depth_inside(std::span<const Vec2> poly, Vec2 p) {
  double d = std::numeric_limits<double>::infinity();
  const std::size_t n = poly.size();
  for (std::size_t e = 0; e < n; ++e) {
    const Vec2 a = poly[e];
    const Vec2 t = poly[(e + 1) % n] - a;
    const double len = norm(t);
    if (len == 0.0) continue;
    d = std::min(d, std::abs(cross(t, p - a)) / len);
  }
  return d;
}

enum : std::uint8_t { kNeither = 0, kOnA = 1, kOnB = 2, kOnBoth = 3 };

} // namespace

namespace {

// True if every vertex of q lies outside the line of edge e of p (CCW: the
// inside is on the left) by more than 1e-9·|edge|.
bool edge_separates(std::span<const Vec2> p, std::size_t e, std::span<const Vec2> q) {
  const Vec2 p0 = p[e], t = p[e + 1 == p.size() ? 0 : e + 1] - p0;
  const double limit = -1e-9 * dot(t, t); // cross(t, v − p0) = |t| × signed distance
  for (const Vec2& v : q)
    if (!(cross(t, v - p0) < limit)) return false;
  return true;
}

bool numbered_edge_separates(std::span<const Vec2> a, std::span<const Vec2> b, std::size_t k) {
  return k < a.size() ? edge_separates(a, k, b) : edge_separates(b, k - a.size(), a);
}

} // namespace

int separating_edge(std::span<const Vec2> a, std::span<const Vec2> b, int hint) {
  const std::size_t edges = a.size() + b.size();
  if (hint >= 0 && static_cast<std::size_t>(hint) < edges && numbered_edge_separates(a, b, static_cast<std::size_t>(hint)))
    return hint;
  for (std::size_t k = 0; k < edges; ++k)
    if (static_cast<int>(k) != hint && numbered_edge_separates(a, b, k)) return static_cast<int>(k);
  return -1;
}

bool overlap_geometry(std::span<const Vec2> a, std::span<const Vec2> b, Vec2 ca, Vec2 cb, OverlapScratch& s,
                      OverlapGeometry& g) {
  clip_convex(a, b, s.poly, s.tmp);
  const std::size_t n = s.poly.size();
  if (n < 3) return false;
  const PolygonMoments m = polygon_moments(s.poly);
  if (!(m.area > 0.0)) return false;
  g.area = m.area;
  g.centroid = m.centroid;

  // Tolerance for "this edge lies on that boundary": relative to the overlap's
  // size (the clipped vertices are exact up to a few ulps of the coordinates),
  // plus the round-off of the absolute coordinates.
  double xmin = s.poly[0].x, xmax = xmin, ymin = s.poly[0].y, ymax = ymin, big = 0.0;
  for (const Vec2& p : s.poly) {
    xmin = std::min(xmin, p.x), xmax = std::max(xmax, p.x);
    ymin = std::min(ymin, p.y), ymax = std::max(ymax, p.y);
    big = std::max({big, std::abs(p.x), std::abs(p.y)});
  }
  const double size = std::hypot(xmax - xmin, ymax - ymin);
  const double tol = 1e-9 * size + 64.0 * std::numeric_limits<double>::epsilon() * big;

  // Label each overlap edge by the boundary it lies on; sum the midpoints of
  // the pure A and pure B chains (for the orientation of n).
  s.label.resize(n);
  Vec2 chain_a, chain_b;
  double len_a = 0.0, len_b = 0.0;
  for (std::size_t k = 0; k < n; ++k) {
    const Vec2 p = s.poly[k], q = s.poly[(k + 1) % n];
    const Vec2 mid = (p + q) * 0.5;
    const bool on_a = depth_inside(a, mid) <= tol;
    const bool on_b = depth_inside(b, mid) <= tol;
    std::uint8_t l = on_a ? (on_b ? kOnBoth : kOnA) : (on_b ? kOnB : kNeither);
    if (l == kNeither) l = kOnBoth; // cannot happen in exact arithmetic: treat as ambiguous
    s.label[k] = l;
    const double len = norm(q - p);
    if (l == kOnA) chain_a += mid * len, len_a += len;
    if (l == kOnB) chain_b += mid * len, len_b += len;
  }

  // Crossings: between a pure-A and a pure-B edge (in either order), with any
  // run of ambiguous edges between them collapsed to the run's midpoint.
  s.crossings.clear();
  std::size_t first_pure = n;
  for (std::size_t k = 0; k < n; ++k)
    if (s.label[k] != kOnBoth) {
      first_pure = k;
      break;
    }
  if (first_pure < n) {
    std::size_t prev = first_pure;
    for (std::size_t step = 1; step <= n; ++step) {
      const std::size_t k = (first_pure + step) % n;
      if (s.label[k] == kOnBoth) continue;
      if (s.label[k] != s.label[prev]) {
        const Vec2 end_prev = s.poly[(prev + 1) % n]; // last vertex of the previous pure edge
        const Vec2 start_next = s.poly[k];
        s.crossings.push_back((end_prev + start_next) * 0.5);
      }
      prev = k;
    }
  }

  g.from_crossings = false;
  if (s.crossings.size() >= 2 && len_a > 0.0 && len_b > 0.0) {
    std::size_t bi = 0, bj = 1;
    double best = -1.0;
    for (std::size_t i = 0; i < s.crossings.size(); ++i)
      for (std::size_t j = i + 1; j < s.crossings.size(); ++j) {
        const Vec2 d = s.crossings[j] - s.crossings[i];
        if (dot(d, d) > best) best = dot(d, d), bi = i, bj = j;
      }
    const Vec2 p1 = s.crossings[bi], p2 = s.crossings[bj];
    const double len = norm(p2 - p1);
    if (len > tol) {
      Vec2 nrm = perp(p2 - p1) / len;
      // A's boundary inside B is the side of the overlap towards j.
      if (dot(nrm, chain_a / len_a - chain_b / len_b) < 0.0) nrm = -nrm;
      g.normal = nrm;
      g.line_start = p1;
      g.line_end = p2;
      g.line_length = len;
      g.from_crossings = true;
    }
  }
  if (!g.from_crossings) {
    const Vec2 d = cb - ca;
    const double len = norm(d);
    g.normal = len > 0.0 ? d / len : Vec2{1.0, 0.0};
    g.line_start = g.line_end = g.centroid;
    g.line_length = 0.0;
  }
  return true;
}

} // namespace dem
