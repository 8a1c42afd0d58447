// CSPH penalty contact (see contact.h; docs/method.md, the "Contact: …" sections; docs/stability.md).
#include "physics/contact.h"

#include <algorithm>
#include <cmath>
#include <tuple>

#include "core/ordered_sum.h"
#include "kernel/cubic_spline.h"
#include "kernel/gaussian_ring.h"
#include "material/body_model.h"
#include "physics/friction.h"

namespace csph {

namespace {

// The axisymmetric colour-potential kernel's cut-off, in units of h (ColourRing): at 3h the shifted
// Gaussian is the Gaussian within 1e-3 (its shift e^{−9}(10 − t)), so that its sums near the axis
// (a 3D ball) and far from it (a cylinder along the ring) agree as the uncut Gaussian's do; cut at
// 2h the shift is e^{−4}(5 − t), the kernel narrower, and the half-space curve, its far-from-axis
// form, 12 % off on the axis.
constexpr double kColourCut = 3.0;

// The pair's force on the lower-index particle, computed from the pair in (low, high) order so
// that both sides get bit-identical, opposite forces.
struct PairResult {
  Vec2 f;          // force on `low`, N
  double p = 0.0;  // penetration, m (> 0: acting)
  double power = 0.0;    // the rate term's dissipation, W
  double k = 0.0, c = 0.0;  // the pair's spring (N/m) and dashpot (N s/m)
  bool active = false;
};

// Eqs. 22–23: the pair's normal, from a's and b's outward normals and r_ab = x_b − x_a. Within
// the critical angle the one of n_a, −n_b and their average that sees the pair farthest apart.
Vec2 pair_normal(const Vec2& na, const Vec2& nb, const Vec2& rab, double cos_c) {
  Vec2 avg = na - nb;
  const double an = avg.norm();
  avg = an > 0.0 ? Vec2(avg / an) : na;
  if (-na.dot(nb) > cos_c) {  // θ < θc
    Vec2 nav = na;
    double best = rab.dot(na);
    if (rab.dot(-nb) > best) { best = rab.dot(-nb); nav = -nb; }
    if (rab.dot(avg) > best) nav = avg;
    return nav;
  }
  return avg;
}

// Eq. 21: the pair (spacings da, db) at squared distance dist2 is a contact candidate.
bool within_eq21(double da, double db, double dist2) {
  const double lim = std::max(0.5 * da, 0.5 * db);
  return dist2 <= lim * lim + 0.25 * (da + db) * (da + db);
}

// The area a particle stands for in the colour sums' (r, z) plane: m/ρ, per radian·r in
// axisymmetry with r no smaller than the first row's d/2 (a particle pushed onto the axis
// would otherwise blow the sum up).
double meridian_area(const ParticleSet& ps, int j, bool axi) {
  const double vol = ps.m[j] / ps.rho[j];
  return axi ? vol / (2.0 * M_PI * std::max(ps.x[j][0], 0.5 * ps.spacing[j])) : vol;
}

}  // namespace

Contact::Contact(const ContactSetup& setup, const std::vector<BodyModel>& models)
    : geometry_(setup.geometry), h_(setup.h), gauss_cutoff_(setup.kernel_cutoff), options_(setup.options) {
  for (const auto& m : models) E_.push_back(m.E);
  body_force_z_.assign(models.size(), 0.0);
}

double Contact::reach(const ParticleSet& ps) const {
  // The colour kernel's support (signed gap; also the overlap measure's reach), and Eq. 21's
  // reach for the largest particles, sqrt((d/2)² + d²) = 1.118 d (paper).
  double dmax = 0.0;
  for (std::size_t i = 0; i < ps.size(); ++i) dmax = std::max(dmax, ps.spacing[i]);
  // The colour potential in axisymmetry: its kernel's kColourCut·h.
  const double colour =
      options_.formulation == ContactFormulation::colour_potential && geometry_ == Geometry::axisymmetric ? kColourCut : 2.0;
  return std::max(colour * h_, std::sqrt(1.25) * dmax) * (1.0 + 1e-9);
}

void Contact::set_candidates(const ParticleSet& ps, const CellList& cells, const std::vector<Vec2>& x,
                             double skin) {
  const std::vector<unsigned char> all(x.size(), 1);
  cells.cross_body_neighbors(x, ps.body, all, reach(ps) + skin, cand_);
  near_.clear();
  for (std::size_t i = 0; i < x.size(); ++i)
    if (cand_.offset[i + 1] > cand_.offset[i]) near_.push_back(int(i));
}

void Contact::find_boundaries(const ParticleSet& ps, const NeighborList& nl) {
  const int n = int(ps.size());
  const bool axi = geometry_ == Geometry::axisymmetric;
  const CubicSpline2D w{h_};
  const double w0 = w.value(0.0);
  boundary_.assign(n, 0);
  // Not evaluated ("near" search, farther than the reach from every other body): −1.
  colour_.assign(n, options_.boundary_search == BoundarySearch::all ? 0.0 : -1.0);
  normal_.assign(n, Vec2(0, 0));
  // Eq. 19: V_j = dr·dz (the paper), the particle's current area m/ρ (per radian·r), or the
  // smaller of the two sums ("smaller": a face flagged if either says so — m/ρ keeps a compressed
  // face a face, dr·dz the rows next to the axis, where m/(2πρr) scatters).
  const bool sq = options_.colour_volume != ColourVolume::mass_density, md = options_.colour_volume != ColourVolume::spacing_squared;
  auto area_md = [&](int j) { return meridian_area(ps, j, axi); };
  const bool all = options_.boundary_search == BoundarySearch::all;
  const bool debris_boundary = options_.debris == DebrisContact::boundary;
  const int count = all ? n : int(near_.size());
#pragma omp parallel for schedule(static)
  for (int k = 0; k < count; ++k) {
    const int i = all ? k : near_[k];
    const Vec2 xi = ps.x[i];
    double s_sq = 0.0, s_md = 0.0;
    Vec2 g_sq(0, 0), g_md(0, 0);
    bool self_seen = false;
    for (int q = nl.offset[i]; q < nl.offset[i + 1]; ++q) {
      const int j = nl.index[q];
      const double Vsq = ps.spacing[j] * ps.spacing[j], Vmd = md ? area_md(j) : 0.0;
      if (j == i) self_seen = true;
      const Vec2 d = xi - ps.x[j];
      const double dist = d.norm();
      // (the paper's order of operations, so that "spacing_squared" sums as it always did)
      const double wd = w.value(dist), gd = w.grad_factor(dist);
      s_sq += wd * Vsq;
      g_sq -= gd * Vsq * d;  // ∇_i W = −g d
      if (md) {
        s_md += wd * Vmd;
        g_md -= gd * Vmd * d;
      }
      if (axi) {  // mirror particle of j across the axis, at (−r_j, z_j)
        const Vec2 dm(xi[0] + ps.x[j][0], d[1]);
        const double distm = dm.norm();
        if (distm < 2.0 * h_) {
          const double wm = w.value(distm), gm = w.grad_factor(distm);
          s_sq += wm * Vsq;
          g_sq -= gm * Vsq * dm;
          if (md) {
            s_md += wm * Vmd;
            g_md -= gm * Vmd * dm;
          }
        }
      }
    }
    if (!self_seen) {
      s_sq += w0 * ps.spacing[i] * ps.spacing[i];
      if (md) s_md += w0 * area_md(i);
    }
    const bool use_md = md && (!sq || s_md < s_sq);
    const double s = use_md ? s_md : s_sq;
    const Vec2 grad = use_md ? g_md : g_sq;
    colour_[i] = s;
    // contact.debris "boundary": a failed particle near another body is a boundary particle
    // whatever its colour sum (debris packed against the other body, its volume m/ρ grown as it
    // opens up, reads a full support and lost the flag: the other body then ran through it).
    if (s < options_.boundary_threshold || (debris_boundary && ps.failed[i])) {
      const double g = grad.norm();
      if (g > 0.0) {
        boundary_[i] = 1;
        normal_[i] = -grad / g;
      }
    }
  }
}

namespace {

// The colour of a half-plane seen from a point at height u·h above its edge (u < 0: inside),
// c(u) = ∫∫_{z' < 0} W(|x − x'|) dA for the 2D cubic B-spline: the continuum limit of the lattice
// sum over a flat face whose surface lies half a spacing beyond its particles' centres. Tabled
// once over u ∈ [−2, 2] (c = 1 below, 0 above), decreasing.

struct HalfPlaneColour {
  static constexpr int kN = 801;
  std::vector<double> c;  // c[k] at u = −2 + 4k/(kN − 1)
  // gaussian_ring: the colour-potential kernel's colour of a half-space in axisymmetry, Σ V_j W_s
  // with the shifted ring kernel (kernel/gaussian_ring.h: ColourRing, cut at a meridian distance
  // of kColourCut·h), far from the axis (r ≫ h): there it is the plane kernel G(ρ²)/(π n_c) spread
  // along the ring, G(t) = e^{−t} − e^{−t_c}(1 + t_c − t), so that the sum over the half-space is
  // L(z) = ∫ G(x² + z²) dx/(π n_c) = [√π e^{−z²} erf(a) − e^{−t_c}(2a(1 + t_c − z²) − 2a³/3)]/(π n_c),
  // a = √(t_c − z²), and c(u) = ∫_{−cut}^{−u} L dz (deep inside c → 1, the kernel's own sum),
  // tabled over u ∈ [−2, 2] as the spline's (beyond 2 the colour's tail, where no depth is > 0).
  explicit HalfPlaneColour(bool gaussian_ring = false) : c(kN) {
    const CubicSpline2D w{1.0};
    // L(z) = ∫ W(√(x² + z²)) dx, Simpson over x ∈ [−2, 2]; then c(u) = ∫_{−2}^{−u} L(z) dz.
    auto line = [&](double z) {
      const int m = 400;
      double sum = 0.0;
      for (int k = 0; k <= m; ++k) {
        const double x = -2.0 + 4.0 * k / m;
        const double f = w.value(std::sqrt(x * x + z * z));
        sum += f * (k == 0 || k == m ? 1.0 : (k % 2 ? 4.0 : 2.0));
      }
      return sum * (4.0 / m) / 3.0;
    };
    const double cut = gaussian_ring ? kColourCut : 2.0, tc = cut * cut;
    auto ring_line = [&](double z) {
      const double a = std::sqrt(std::max(0.0, tc - z * z));
      const double g = std::sqrt(M_PI) * std::exp(-z * z) * std::erf(a) -
                       std::exp(-tc) * (2.0 * a * (1.0 + tc - z * z) - 2.0 * a * a * a / 3.0);
      return g / (M_PI * ColourRing::plane_mass(tc));
    };
    // c at u = ∫ over z from −cut to −u (= the cumulative trapezoid over z ∈ [−cut, cut] at
    // z = −u), on the table's step; normalised by its own total (the quadrature's 1e-5 off 1).
    const double dz = 4.0 / (kN - 1);
    const int nz = int(std::lround(2.0 * cut / dz));
    std::vector<double> L(nz + 1), cum(nz + 1, 0.0);
    for (int k = 0; k <= nz; ++k) {
      const double z = -cut + k * dz;
      L[k] = gaussian_ring ? ring_line(z) : line(z);
    }
    for (int k = 1; k <= nz; ++k) cum[k] = cum[k - 1] + 0.5 * dz * (L[k - 1] + L[k]);
    for (int k = 0; k < kN; ++k) {  // u_k = −2 + k dz: z = −u_k = 2 − k dz, index (cut + 2)/dz − k
      const int at = int(std::lround((cut + 2.0) / dz)) - k;
      c[k] = cum[at] / cum[nz];
    }
  }
  // u with c(u) = colour (c is decreasing in u), by bisection on the table.
  double height(double colour) const { return height_slope(colour).first; }
  // u(colour) and du/dc (< 0) of the table's linear interpolation: a continuous, piecewise linear
  // function of the colour (slope 0 outside the table, where u is clamped to ±2).
  std::pair<double, double> height_slope(double colour) const {
    if (colour >= c.front()) return {-2.0, 0.0};
    if (colour <= c.back()) return {2.0, 0.0};
    int lo = 0, hi = kN - 1;
    while (hi - lo > 1) {
      const int mid = (lo + hi) / 2;
      (c[mid] > colour ? lo : hi) = mid;
    }
    const double t = (c[lo] - colour) / (c[lo] - c[hi]);
    return {-2.0 + 4.0 * (lo + t) / (kN - 1), -4.0 / ((kN - 1) * (c[lo] - c[hi]))};
  }
};

const HalfPlaneColour& half_plane_colour() {
  static const HalfPlaneColour table;
  return table;
}

const HalfPlaneColour& half_space_ring_colour() {
  static const HalfPlaneColour table(true);
  return table;
}

}  // namespace

void Contact::measure_overlap(const ParticleSet& ps) {
  // The other body's colour at x_i, c_B = Σ_{j ∈ B} W_ij A_j (A_j = m/ρ, per radian·r in
  // axisymmetry, with the axis mirror images), read as a height above B's surface on the flat
  // face's curve c(u) (contact.h). No boundary flag or normal enters: a shocked, disordered face
  // reads as well as a lattice one.
  const int m = int(near_.size());
  const bool axi = geometry_ == Geometry::axisymmetric;
  const CubicSpline2D w{h_};
  const HalfPlaneColour& table = half_plane_colour();
  auto area = [&](int j) { return meridian_area(ps, j, axi); };
  double best_m = 0.0, best_sp = 0.0;
  int best_i = -1;
#pragma omp parallel
  {
    double lm = 0.0, lsp = 0.0;
    int li = -1;
#pragma omp for schedule(static)
    for (int k = 0; k < m; ++k) {
      const int i = near_[k];
      const Vec2 xi = ps.x[i];
      double deepest = 0.0, deepest_sp = 0.0;
      // The candidates are sorted by index and a body's particles are contiguous: one body's
      // sum at a time.
      int q = cand_.offset[i];
      const int qend = cand_.offset[i + 1];
      while (q < qend) {
        const int b = ps.body[cand_.index[q]];
        double c = 0.0, dsum = 0.0, wsum = 0.0;
        for (; q < qend && ps.body[cand_.index[q]] == b; ++q) {
          const int j = cand_.index[q];
          const double Aj = area(j);
          const Vec2 d = xi - ps.x[j];
          double wj = w.value(d.norm());
          if (axi) wj += w.value(Vec2(xi[0] + ps.x[j][0], d[1]).norm());
          c += wj * Aj;
          dsum += wj * Aj * ps.spacing[j];
          wsum += wj * Aj;
        }
        if (!(wsum > 0.0)) continue;
        const double s = table.height(c) * h_;  // i's centre above B's surface
        const double o = 0.5 * ps.spacing[i] - s;  // i's surface past B's
        if (o > deepest) {
          deepest = o;
          deepest_sp = o / (0.5 * (ps.spacing[i] + dsum / wsum));
        }
      }
      overlap_[i] = deepest;
      if (deepest > lm) { lm = deepest; li = i; }
      lsp = std::max(lsp, deepest_sp);
    }
#pragma omp critical
    {
      if (lm > best_m || (lm == best_m && li >= 0 && (best_i < 0 || li < best_i))) { best_m = lm; best_i = li; }
      best_sp = std::max(best_sp, lsp);
    }
  }
  max_overlap_m_ = best_m;
  max_overlap_sp_ = best_sp;
  max_overlap_particle_ = best_i;
}

void Contact::paper_forces(const ParticleSet& ps) {
  const bool axi = geometry_ == Geometry::axisymmetric;
  const double cos_c = std::cos(options_.critical_angle_deg * M_PI / 180.0);
  const GaussianRing ring{h_, gauss_cutoff_};
  const CubicSpline2D spline{h_};
  const double scale = options_.penalty_scale;
  const bool use_stiffness = options_.stiffness == StiffnessCoefficient::youngs;
  const bool p_wave = options_.stiffness == StiffnessCoefficient::p_wave;
  const bool approach_only = options_.damping == ContactDamping::approach_only;
  const double mu = options_.friction;

  auto pair = [&](int a, int b) {  // a < b
    PairResult r;
    const double da = ps.spacing[a], db = ps.spacing[b];
    const Vec2 rab = ps.x[b] - ps.x[a];
    const double dist2 = rab.squaredNorm();
    if (!within_eq21(da, db, dist2)) return r;
    const Vec2 nav = pair_normal(normal_[a], normal_[b], rab, cos_c);
    const double p = 0.5 * (da + db) - std::abs(rab.dot(nav));  // Eq. 24
    if (!(p > 0.0)) return r;
    const double pdot = (ps.v[a] - ps.v[b]).dot(nav);          // Eq. 25
    const double za = ps.rho[a] * ps.cs[a], zb = ps.rho[b] * ps.cs[b];
    const double zstar = za * zb / (za + zb);
    const double ea = E_[ps.body[a]], eb = E_[ps.body[b]];
    const double estar = use_stiffness ? ea * eb / (ea + eb)
                         : p_wave      ? za * ps.cs[a] * zb * ps.cs[b] / (za * ps.cs[a] + zb * ps.cs[b])
                                       : 0.0;
    const double d0 = 0.5 * (da + db);
    double wk, aw;  // kernel value and the symmetrised A_i V_j
    const double va = ps.m[a] / ps.rho[a], vb = ps.m[b] / ps.rho[b];
    if (axi) {
      wk = ring.eval(ps.x[a][0], ps.x[b][0], dist2).w;
      const double Aa = 2.0 * M_PI * ps.x[a][0] * h_, Ab = 2.0 * M_PI * ps.x[b][0] * h_;
      aw = 0.5 * (Aa * vb + Ab * va);
    } else {
      wk = spline.value(std::sqrt(dist2));
      aw = 0.5 * (h_ * vb + h_ * va);
    }
    const double coef = scale * wk * aw;
    // contact.damping "paper": the signed rate term, the total imposed "only if it has a positive
    // value" (never attractive); "approach_only": the rate term acts only while approaching.
    double damp = zstar * pdot;
    if (approach_only && damp < 0.0) damp = 0.0;
    const double spring = estar * p / d0;
    if (damp + spring <= 0.0) return r;  // would pull: no force
    const double fmag = (damp + spring) * coef;
    r.f = -fmag * nav;
    r.p = p;
    r.active = true;
    r.power = damp * pdot * coef;
    if (mu > 0.0) {  // contact.friction: bounded by μ·fmag, the pair's own dashpot below it
      const Vec2 vab = ps.v[a] - ps.v[b];
      const Vec2 ft = coulomb_tangential(mu, fmag, nav, vab, zstar * coef);
      r.f += ft;
      r.power -= ft.dot(vab);  // ≥ 0: friction's dissipation
    }
    r.k = estar / d0 * coef;
    r.c = zstar * coef;
    return r;
  };

  const int m = int(near_.size());
  // acc[0] the pairs, acc[1] the damping power, acc[2] the springs' energy, summed in a fixed
  // order (core/ordered_sum.h).
  const auto [pairs, power, energy] = ordered_sum<3, 64, true>(m, [&](int q, std::array<double, 3>& acc) {
    double& pairs = acc[0];
    double& power = acc[1];
    const int i = near_[q];
    if (!boundary_[i]) return;
    Vec2 f(0, 0);
    double pmax = 0.0, k = 0.0, c = 0.0;
    for (int s = cand_.offset[i]; s < cand_.offset[i + 1]; ++s) {
      const int j = cand_.index[s];
      if (!boundary_[j]) continue;
      const bool low = i < j;
      const PairResult r = low ? pair(i, j) : pair(j, i);
      if (!r.active) continue;
      f += low ? r.f : Vec2(-r.f);
      pmax = std::max(pmax, r.p);
      k += r.k;
      c += r.c;
      if (low) {
        ++pairs;
        power += r.power;
        acc[2] += 0.5 * r.k * r.p * r.p;  // the spring's ½ k p² (its force k p along n_av)
      }
    }
    force_[i] = f;
    penetration_[i] = pmax;
    stiff_[i] = k;
    dashpot_[i] = c;
  });
  active_pairs_ = int(pairs);
  damping_power_ = power;
  spring_energy_ = energy;
}

void Contact::signed_gap_forces(const ParticleSet& ps) {
  const double cos_c = std::cos(options_.critical_angle_deg * M_PI / 180.0);
  const CubicSpline2D spline{h_};
  const double scale = options_.penalty_scale;
  const bool approach_only = options_.damping == ContactDamping::approach_only;
  const bool p_wave = options_.stiffness == StiffnessCoefficient::p_wave;
  const bool youngs = options_.stiffness == StiffnessCoefficient::youngs;
  const double mu = options_.friction;

  // The pair's geometry and contact stress, computed in (low, high) order (bit-identical from
  // both sides). σ ≤ 0 (separating faster than the spring pushes): no force, no weight.
  struct Geo {
    Vec2 n;
    double p = 0.0, pdot = 0.0, w = 0.0, sigma = 0.0, damp = 0.0, kmod = 0.0, zstar = 0.0, d0 = 0.0;
    bool active = false;
  };
  auto geo = [&](int a, int b) {
    Geo g;
    const Vec2 rab = ps.x[b] - ps.x[a];
    const double dist2 = rab.squaredNorm();
    const double da = ps.spacing[a], db = ps.spacing[b];
    if (!within_eq21(da, db, dist2)) return g;  // as the paper
    g.n = pair_normal(normal_[a], normal_[b], rab, cos_c);
    g.d0 = 0.5 * (da + db);
    g.p = g.d0 - rab.dot(g.n);  // signed: grows on past the centres' crossing
    if (!(g.p > 0.0)) return g;
    g.pdot = (ps.v[a] - ps.v[b]).dot(g.n);
    const double za = ps.rho[a] * ps.cs[a], zb = ps.rho[b] * ps.cs[b];
    g.zstar = za * zb / (za + zb);
    double ka = 0.0, kb = 0.0;
    if (p_wave) {  // ρ c² of the current state (c: the longitudinal speed, bulk and shear)
      ka = za * ps.cs[a];
      kb = zb * ps.cs[b];
    } else if (youngs) {
      ka = E_[ps.body[a]];
      kb = E_[ps.body[b]];
    }
    // The harmonic mean of the two moduli (twice the paper's series E*): a flat face pressed
    // by p carries K p/d0, the stress of one spacing of the material strained by p/d0.
    g.kmod = ka > 0.0 && kb > 0.0 ? 2.0 * ka * kb / (ka + kb) : 0.0;
    g.damp = g.zstar * g.pdot;
    if (approach_only && g.damp < 0.0) g.damp = 0.0;
    g.sigma = scale * (g.damp + g.kmod * g.p / g.d0);
    if (!(g.sigma > 0.0)) return g;
    g.w = spline.value(std::sqrt(dist2));
    g.active = g.w > 0.0;
    return g;
  };

  const int m = int(near_.size());
  // Pass 1: each acting pair's geometry (cached per candidate slot) and S_i = Σ w.
  std::vector<Geo> cache(cand_.index.size());
#pragma omp parallel for schedule(dynamic, 64)
  for (int q = 0; q < m; ++q) {
    const int i = near_[q];
    double s = 0.0;
    if (boundary_[i])
      for (int t = cand_.offset[i]; t < cand_.offset[i + 1]; ++t) {
        const int j = cand_.index[t];
        if (!boundary_[j]) continue;
        cache[t] = i < j ? geo(i, j) : geo(j, i);
        if (cache[t].active) s += cache[t].w;
      }
    wsum_[i] = s;
  }
  // Pass 2: F_ij = σ_ij ½(A_i w/S_i + A_j w/S_j) n on the low particle (opposite on the high);
  // acc[2] the springs' energy ½ k p², k = K share/d0 the pair's spring.
  const auto [pairs, power, energy] = ordered_sum<3, 64, true>(m, [&](int q, std::array<double, 3>& acc) {
    double& pairs = acc[0];
    double& power = acc[1];
    const int i = near_[q];
    if (!boundary_[i] || !(wsum_[i] > 0.0)) return;
    Vec2 f(0, 0);
    double pmax = 0.0, k = 0.0, c = 0.0;
    for (int t = cand_.offset[i]; t < cand_.offset[i + 1]; ++t) {
      const Geo& g = cache[t];
      if (!g.active) continue;
      const int j = cand_.index[t];
      const int a = std::min(i, j), b = std::max(i, j);
      const double Aa = ps.m[a] / (ps.rho[a] * ps.spacing[a]), Ab = ps.m[b] / (ps.rho[b] * ps.spacing[b]);
      const double share = 0.5 * g.w * (Aa / wsum_[a] + Ab / wsum_[b]);  // m²
      Vec2 fa = -(g.sigma * share) * g.n;  // on a
      double fric_power = 0.0;
      if (mu > 0.0) {  // contact.friction: bounded by μ σ share, the pair's own dashpot below it
        const Vec2 vab = ps.v[a] - ps.v[b];
        const Vec2 ft = coulomb_tangential(mu, g.sigma * share, g.n, vab, scale * g.zstar * share);
        fa += ft;
        fric_power = -ft.dot(vab);
      }
      f += i == a ? fa : Vec2(-fa);
      pmax = std::max(pmax, g.p);
      k += scale * g.kmod / g.d0 * share;
      c += scale * g.zstar * share;
      if (i == a) {
        ++pairs;
        power += scale * g.damp * g.pdot * share + fric_power;
        acc[2] += 0.5 * scale * g.kmod / g.d0 * share * g.p * g.p;
      }
    }
    force_[i] = f;
    penetration_[i] = pmax;
    stiff_[i] = k;
    dashpot_[i] = c;
  });
  active_pairs_ = int(pairs);
  damping_power_ = power;
  spring_energy_ = energy;
}

void Contact::potential_forces(const ParticleSet& ps) {
  // contact.formulation "colour_potential" (contact.h): each particle i near another body B has
  // the energy U_iB = ½ (K/2) δ_i² A_i/d0, δ_i = d_i/2 − s(c_B(x_i)) its surface's depth past B's
  // surface read from B's colour at x_i, A_i = V_i/d_i its face. The forces are −∂U/∂x of every
  // particle whose position enters U_iB: through c_B, and through the colour-weighted means of B's
  // modulus and spacing in K and d0. Pair forces, so momentum (and, in plane strain, angular
  // momentum) hold to round-off, and with the particles' own parameters (ρ, c, m, d) held still
  // the forces are the exact gradient of Σ U (tests/unit/colour_potential_test.cpp).
  // The rate term ½ Z* δ̇_i acts along ∇c: its power is −½ Z* A_i δ̇_i² ≤ 0.
  const int m = int(near_.size());
  const int nb = int(E_.size());
  const bool axi = geometry_ == Geometry::axisymmetric;
  const CubicSpline2D w{h_};
  const double scale = options_.penalty_scale;
  const bool approach_only = options_.damping == ContactDamping::approach_only;
  const bool p_wave = options_.stiffness == StiffnessCoefficient::p_wave;
  const bool youngs = options_.stiffness == StiffnessCoefficient::youngs;
  // The colour's kernel and volumes: plane strain the 2D cubic spline over areas m/ρ per unit
  // depth; axisymmetric the shifted ring kernel (kernel/gaussian_ring.h: ColourRing, cut at
  // kColourCut·h = 3h, it and its gradient zero there) over the rings' volumes m/ρ, so that a
  // ring's share of a force follows its volume (with meridian areas m/(2πρr) and images, the light
  // rings next to the axis took the same force as the outer ones and were crushed onto it: a blunt
  // projectile at 250 m/s, h = 0.6 mm, threw a plate particle up at 1,450 m/s).
  // Kern: W_ij and −∇_i W_ij, −∇_j W_ij.
  const ColourRing ring{h_, kColourCut};
  const double cut = axi ? kColourCut : 2.0;
  const double reach2 = cut * cut * h_ * h_;
  struct Kern {
    double w = 0.0;
    Vec2 ei{0, 0}, ej{0, 0};
  };
  auto kern = [&](int i, int j) {
    Kern k;
    const Vec2 d = ps.x[i] - ps.x[j];
    const double dist2 = d.squaredNorm();
    if (!(dist2 < reach2)) return k;
    if (axi) {
      const ColourRing::Eval e = ring.eval(ps.x[i][0], ps.x[j][0], d[1]);
      k.w = e.w;
      k.ei = Vec2(-e.dri, -e.dz);
      k.ej = Vec2(-e.drj, e.dz);
    } else {
      const double dist = std::sqrt(dist2);
      k.w = w.value(dist);
      k.ei = w.grad_factor(dist) * d;
      k.ej = -k.ei;
    }
    return k;
  };
  auto vol = [&](int j) { return ps.m[j] / ps.rho[j]; };
  // A particle's modulus in K (the signed gap's: ρc² of its state, or its body's E).
  auto modulus = [&](int j) { return p_wave ? ps.rho[j] * ps.cs[j] * ps.cs[j] : youngs ? E_[ps.body[j]] : 0.0; };
  const HalfPlaneColour& table = axi ? half_space_ring_colour() : half_plane_colour();
  // Past one h of depth (u < −1) the table's u(c) flattens (c → 1, du/dc → −∞ with the noise of a
  // disordered lattice): δ(c) goes on linearly with the slope at u = −1, still a continuous
  // function of c, so the forces stay the exact gradient of the energy.
  constexpr int kCl = (HalfPlaneColour::kN - 1) / 4;  // u = −1
  const double c_cl = table.c[kCl];
  const double s_cl = -4.0 / ((HalfPlaneColour::kN - 1) * (table.c[kCl] - table.c[kCl + 1]));

  const std::size_t slots = std::size_t(ps.size()) * nb;
  phi_.assign(slots, 0.0);
  phis_.assign(slots, 0.0);
  psi_.assign(slots, 0.0);
  chi_.assign(slots, 0.0);
  kbar_.assign(slots, 0.0);
  dbar_.assign(slots, 0.0);
  own_spring_k_.assign(slots, 0.0);
  own_dashpot_c_.assign(slots, 0.0);
  grad_weight_sum_.assign(slots, 0.0);
  // Pass 1: per particle and other body, the colour c, its gradient and rate, the depth δ, B's
  // colour-weighted modulus k̄ and spacing d̄, and the energy's derivatives: φ = ∂U/∂c (with the
  // rate term's share), ψ = (∂U/∂k̄)/c and χ = (∂U/∂d̄)/c, so that a neighbour j of B enters the
  // gradient of U_iB with the weight V_j (φ + ψ (k_j − k̄) + χ (d_j − d̄)) on ∇W_ij.
  // acc: [0] acting pairs, [1] the rate term's dissipation, [2] Σ U, [3] the part of dΣU/dt that
  // comes from the particles' own volumes V_i in A_i (rates dV/dt = −V ρ̇/ρ).
  const auto [pairs, power, energy, vpow_own] = ordered_sum<4, 64, true>(m, [&](int k, std::array<double, 4>& acc) {
    const int i = near_[k];
    const Vec2 vi = ps.v[i];
    const double Vi = vol(i);
    const double zi = ps.rho[i] * ps.cs[i];
    int q = cand_.offset[i];
    const int qend = cand_.offset[i + 1];
    double pmax = 0.0;
    while (q < qend) {
      const int b = ps.body[cand_.index[q]];
      double c = 0.0, cdot = 0.0, gabs = 0.0, zsum = 0.0, ksum = 0.0, dsum = 0.0;
      Vec2 grad(0, 0);
      int count = 0;
      for (; q < qend && ps.body[cand_.index[q]] == b; ++q) {
        const int j = cand_.index[q];
        const Kern kj = kern(i, j);
        if (!(kj.w > 0.0)) continue;
        const double Vj = vol(j);
        const double wt = kj.w;
        const Vec2 gi = -kj.ei;                                    // ∇_i W_ij
        const double rate = -(kj.ei.dot(vi) + kj.ej.dot(ps.v[j]));  // dW_ij/dt
        const double zj = ps.rho[j] * ps.cs[j];
        c += wt * Vj;
        grad += Vj * gi;
        cdot += Vj * rate;
        gabs += Vj * gi.norm();
        zsum += wt * Vj * zj;
        ksum += wt * Vj * modulus(j);
        dsum += wt * Vj * ps.spacing[j];
        ++count;
      }
      if (!(c > 0.0)) continue;
      double u, du;
      if (c < c_cl) std::tie(u, du) = table.height_slope(c);
      else u = -1.0 + s_cl * (c - c_cl), du = s_cl;
      const double delta = 0.5 * ps.spacing[i] - u * h_;
      if (!(delta > 0.0)) continue;
      const double ddc = -h_ * du;  // dδ/dc ≥ 0
      const double ddot = ddc * cdot;
      const double zb = zsum / c, kb = ksum / c, db = dsum / c;
      const double zstar = zi * zb / (zi + zb);
      const double ki = modulus(i);
      const bool stiff = ki > 0.0 && kb > 0.0;
      const double kmod = stiff ? 2.0 * ki * kb / (ki + kb) : 0.0;
      const double d0 = 0.5 * (ps.spacing[i] + db);
      const double Ai = Vi / ps.spacing[i];
      const double spring = 0.5 * kmod * delta / d0;  // the spring's stress, ∂U/∂δ / (scale A_i)
      const double U = scale * 0.25 * kmod * delta * delta * Ai / d0;  // U_iB = ½ (K/2) δ² A_i/d0
      // The rate term, never pulling: where it would outweigh the spring it only cancels it along
      // ∇c (its dissipation then the spring's power, still ≥ 0).
      double damp = 0.5 * zstar * ddot;
      if (approach_only && damp < 0.0) damp = 0.0;
      damp = std::max(damp, -spring);
      const double sigma = scale * (spring + damp);
      const std::size_t slot = std::size_t(i) * nb + b;
      phi_[slot] = sigma * Ai * ddc;
      phis_[slot] = scale * spring * Ai * ddc;
      // ∂U/∂k̄ = U/K ∂K/∂k̄, ∂K/∂k̄ = 2 k_i²/(k_i + k̄)²; ∂U/∂d̄ = −U/(2 d0).
      psi_[slot] = stiff ? U / kmod * 2.0 * ki * ki / ((ki + kb) * (ki + kb)) / c : 0.0;
      chi_[slot] = -0.5 * U / d0 / c;
      kbar_[slot] = kb;
      dbar_[slot] = db;
      const double g2 = ddc * ddc * grad.squaredNorm();
      own_spring_k_[slot] = scale * 0.5 * kmod / d0 * Ai * g2;
      own_dashpot_c_[slot] = scale * 0.5 * zstar * Ai * g2;
      grad_weight_sum_[slot] = gabs;
      acc[1] += scale * damp * Ai * ddot;
      acc[2] += U;
      acc[3] -= U * ps.drho[i] / ps.rho[i];  // ∂U/∂V_i V̇_i, U ∝ A_i ∝ V_i
      if (sigma > 0.0) {
        pmax = std::max(pmax, delta);
        acc[0] += count;
      }
    }
    penetration_[i] = pmax;
  });
  active_pairs_ = int(pairs);
  damping_power_ = power;
  spring_energy_ = energy;

  // Pass 2: the force on i, −∂/∂x_i of U_i (its own energies) and of every U_j whose colour
  // holds i, pair by pair, each pair's the same (bit for bit, opposite in plane strain) from both
  // sides; the stiffness for the step: i's own and its share of j's. (own_dashpot_c_ holds each slot's
  // dashpot.)
  auto weight = [&](std::size_t slot, int j) {  // j's weight on ∇W in the slot's energy
    return vol(j) * (phi_[slot] + psi_[slot] * (modulus(j) - kbar_[slot]) + chi_[slot] * (ps.spacing[j] - dbar_[slot]));
  };
  auto on = [&](std::size_t slot) { return phi_[slot] != 0.0 || psi_[slot] != 0.0 || chi_[slot] != 0.0; };
  // ∂U/∂V_j of the slot's energy (the spring's alone): the same weight on W_ij (c, k̄ and d̄ are
  // sums of W_ij V_j).
  auto vweight = [&](std::size_t slot, int j) {
    return phis_[slot] + psi_[slot] * (modulus(j) - kbar_[slot]) + chi_[slot] * (ps.spacing[j] - dbar_[slot]);
  };
  vpow_.assign(ps.size(), 0.0);
#pragma omp parallel for schedule(dynamic, 64)
  for (int k = 0; k < m; ++k) {
    const int i = near_[k];
    Vec2 f(0, 0);
    double kk = 0.0, cc = 0.0;
    for (int s = 0; s < nb; ++s) {
      kk += own_spring_k_[std::size_t(i) * nb + s];
      cc += own_dashpot_c_[std::size_t(i) * nb + s];
    }
    const double Vi = vol(i);
    const int bi = ps.body[i];
    double pv = 0.0;
    for (int q = cand_.offset[i]; q < cand_.offset[i + 1]; ++q) {
      const int j = cand_.index[q];
      const int bj = ps.body[j];
      const std::size_t si = std::size_t(i) * nb + bj, sj = std::size_t(j) * nb + bi;
      const bool on_i = on(si), on_j = on(sj);
      if (!on_i && !on_j) continue;
      const Kern kj = kern(i, j);
      if (!(kj.w > 0.0)) continue;
      const Vec2 e = kj.ei;  // −∇_i W_ij (W symmetric: also −∇_i of j's sum)
      const double coef = (on_i ? weight(si, j) : 0.0) + (on_j ? weight(sj, i) : 0.0);
      f += coef * e;
      if (on_i) pv -= kj.w * vweight(si, j) * vol(j) * ps.drho[j] / ps.rho[j];  // ∂U_i/∂V_j V̇_j
      // i's share of j's stiffness (and i's pull on j's: j's share of i's, added on j's side).
      if (grad_weight_sum_[sj] > 0.0) {
        const double frac = Vi * e.norm() / grad_weight_sum_[sj];
        kk += own_spring_k_[sj] * frac;
        cc += own_dashpot_c_[sj] * frac;
      }
    }
    force_[i] = f;
    stiff_[i] = kk;
    dashpot_[i] = cc;
    vpow_[i] = pv;
  }
  volume_power_ = vpow_own;
  for (int k = 0; k < m; ++k) volume_power_ += vpow_[near_[k]];
}

void Contact::compute(ParticleSet& ps, const NeighborList& same_body) {
  const int n = int(ps.size());
  find_boundaries(ps, same_body);
  force_.assign(n, Vec2(0, 0));
  penetration_.assign(n, 0.0);
  overlap_.assign(n, 0.0);
  stiff_.assign(n, 0.0);
  dashpot_.assign(n, 0.0);
  wsum_.assign(n, 0.0);
  measure_overlap(ps);
  if (options_.formulation == ContactFormulation::colour_potential) potential_forces(ps);
  else if (options_.formulation == ContactFormulation::signed_gap) signed_gap_forces(ps);
  else paper_forces(ps);

  std::fill(body_force_z_.begin(), body_force_z_.end(), 0.0);
  stable_dt_ = std::numeric_limits<double>::infinity();
  stable_dt_particle_ = -1;
  const bool colour_potential = options_.formulation == ContactFormulation::colour_potential;
  for (const int i : near_) {
    if (!colour_potential && !boundary_[i]) continue;
    body_force_z_[ps.body[i]] += force_[i][1];
    ps.dv[i] += force_[i] / ps.m[i];
    if (stiff_[i] > 0.0 || dashpot_[i] > 0.0) {
      const double w = std::sqrt(2.0 * stiff_[i] / ps.m[i]);
      const double dt = w > 0.0 ? [&] {
        const double z = dashpot_[i] / (ps.m[i] * w);
        return 2.0 * (std::sqrt(1.0 + z * z) - z) / w;
      }()
                                : ps.m[i] / dashpot_[i];
      if (dt < stable_dt_) {
        stable_dt_ = dt;
        stable_dt_particle_ = i;
      }
    }
  }
  engagement_limit(ps);
}

// The step must also hold for a pair that starts acting within it. A particle without an acting
// pair takes, on its first, a whole face's stiffness at once (the signed gap's share w/S is 1 for
// a particle's only pair; the colour potential's (dδ/dc)²|∇c|² jumps from 0 to a face's), and the
// step it enters on was chosen without it: at penalty_scale 30 that step was 5× the spring's
// 2/ω, the entering pairs were thrown back with more energy than they came with, and the rods
// went unstable within 1 µs at any time.cfl (docs/stability.md, "A stiff penalty"). So each such
// particle approaching a particle of another body, which can act within Eq. 21's reach (the
// largest reach of any formulation's pair), limits the step to the longer of the time it takes
// to reach it at the present closing speed and the damped spring's limit with the face's
// stiffness k = penalty_scale·K·A_i/d0 and dashpot c = penalty_scale·Z*·A_i (K and Z* the signed
// gap's: the harmonic mean of the two moduli and the series impedance; A_i = V_i/d_i): the
// steady face's spring of the signed gap, an upper bound of the paper's (whose kernel weight
// carries about a seventh of it) and the colour potential's order. Particles already acting
// keep their pairs' own limit (compute): a new pair there shares the face they already load.
void Contact::engagement_limit(const ParticleSet& ps) {
  const double scale = options_.penalty_scale;
  if (!(scale > 0.0)) return;
  const bool p_wave = options_.stiffness == StiffnessCoefficient::p_wave;
  const bool youngs = options_.stiffness == StiffnessCoefficient::youngs;
  const bool colour_potential = options_.formulation == ContactFormulation::colour_potential;
  for (const int i : near_) {
    if (stiff_[i] > 0.0 || dashpot_[i] > 0.0) continue;
    if (!colour_potential && !boundary_[i]) continue;
    double te = std::numeric_limits<double>::infinity();
    int jn = -1;
    for (int q = cand_.offset[i]; q < cand_.offset[i + 1]; ++q) {
      const int j = cand_.index[q];
      if (!colour_potential && !boundary_[j]) continue;
      const Vec2 r = ps.x[j] - ps.x[i];
      const double dist = r.norm();
      const double dmax = std::max(ps.spacing[i], ps.spacing[j]), dmean = 0.5 * (ps.spacing[i] + ps.spacing[j]);
      const double gap = dist - std::sqrt(0.25 * dmax * dmax + dmean * dmean);  // to Eq. 21's reach
      const double closing = dist > 0.0 ? (ps.v[i] - ps.v[j]).dot(r) / dist : 0.0;
      const double t = gap <= 0.0 ? 0.0 : closing > 0.0 ? gap / closing : std::numeric_limits<double>::infinity();
      if (t < te) {
        te = t;
        jn = j;
      }
    }
    if (jn < 0) continue;
    const int j = jn;
    const double zi = ps.rho[i] * ps.cs[i], zj = ps.rho[j] * ps.cs[j];
    const double ki = p_wave ? zi * ps.cs[i] : youngs ? E_[ps.body[i]] : 0.0;
    const double kj = p_wave ? zj * ps.cs[j] : youngs ? E_[ps.body[j]] : 0.0;
    const double kmod = ki > 0.0 && kj > 0.0 ? 2.0 * ki * kj / (ki + kj) : 0.0;
    const double d0 = 0.5 * (ps.spacing[i] + ps.spacing[j]);
    const double Ai = ps.m[i] / (ps.rho[i] * ps.spacing[i]);
    const double k = scale * kmod / d0 * Ai, c = scale * zi * zj / (zi + zj) * Ai;
    const double w = std::sqrt(2.0 * k / ps.m[i]);
    const double z = w > 0.0 ? c / (ps.m[i] * w) : 0.0;
    const double dt_spring = w > 0.0 ? 2.0 * (std::sqrt(1.0 + z * z) - z) / w : c > 0.0 ? ps.m[i] / c : te;
    const double dt = std::max(te, dt_spring);
    if (dt < stable_dt_) {
      stable_dt_ = dt;
      stable_dt_particle_ = i;
    }
  }
}

double Contact::axial_force_on(int b) const {
  return b >= 0 && b < int(body_force_z_.size()) ? body_force_z_[b] : 0.0;
}

}  // namespace csph
