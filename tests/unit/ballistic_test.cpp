// The Recht–Ipson fit and the ballistic-limit bracket (src/run/ballistic.h).
//
// Tolerances. Exact synthetic points: the parameters are recovered to 1e-6 (relative), what the
// brief asks; the search stops at 1e-13 of its ranges, so the figure measured is far smaller (see
// the comments). Noisy points: the residual speeds carry Gaussian noise of a known sigma, and the
// fitted v_bl is compared with the standard error of a least-squares fit, SE = sigma
// sqrt([(J^T J)^-1]_vbl), J the model's derivatives in (a, p, v_bl) at the true parameters over
// the perforated points, computed here by central differences (independent of the code under
// test). Each draw must lie within 4 SE (a 6e-5 chance of failing for a Gaussian estimate); the
// draws' rms error must be 0.5–1.5 SE (20 draws: the ratio's own spread is 1/sqrt(40) = 0.16,
// so ±0.5 is three of those); the fit's rms residual, pooled over the draws, must be within 20 %
// of sigma sqrt((n_perforated − 3)/n) (180 degrees of freedom: a spread of 5 %, four of them).
// Measured (sigma 3 m/s): SE 3.3 m/s, the largest error 6.9 m/s (2.1 SE), rms error 1.17 SE,
// pooled rms residual 0.98 sigma.
#include <catch2/catch.hpp>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>
#include <vector>

#include "run/ballistic.h"

using namespace csph;

namespace {

std::vector<BallisticPoint> synthetic(const std::vector<double>& speeds, double a, double p, double limit) {
  std::vector<BallisticPoint> pts;
  for (double v : speeds) pts.push_back({v, recht_ipson(v, a, p, limit)});
  return pts;
}

double rel(double got, double want) { return std::abs(got - want) / std::abs(want); }

// Stopped at 200, 250, 300; perforated from 320 to 850 (the limit 312.5 lies in [300, 320]).
const std::vector<double> kSpeeds{200, 250, 300, 320, 340, 370, 400, 450, 500, 600, 700, 850};

}  // namespace

TEST_CASE("the Recht-Ipson relation", "[ballistic]") {
  CHECK(recht_ipson(100.0, 0.8, 2.0, 150.0) == 0.0);
  CHECK(recht_ipson(150.0, 0.8, 2.0, 150.0) == 0.0);
  CHECK(recht_ipson(250.0, 0.8, 2.0, 150.0) == Approx(0.8 * 200.0).epsilon(1e-14));  // a sqrt(250² − 150²)
  CHECK(recht_ipson(300.0, 1.0, 3.0, 0.0) == 300.0);
  // Large p: no overflow of v^p.
  CHECK(std::isfinite(recht_ipson(1e4, 1.0, 400.0, 10.0)));
}

namespace {

// Fits exact points of (a, p, v_bl) at kSpeeds and checks that all three come back to 1e-6.
RechtIpsonFit check_recovery(double a, double p, double limit, const RechtIpsonOptions& o = {}) {
  const RechtIpsonFit f = fit_recht_ipson(synthetic(kSpeeds, a, p, limit), o);
  INFO("true a " << a << " p " << p << " v_bl " << limit << "; fitted a " << f.a << " p " << f.p << " v_bl "
                 << f.ballistic_limit << " rms " << f.rms);
  CHECK(rel(f.a, a) < 1e-6);
  CHECK(rel(f.p, p) < 1e-6);
  CHECK(rel(f.ballistic_limit, limit) < 1e-6);
  CHECK(f.rms < 1e-6 * 300);  // m/s: 1e-6 of the residual speeds' scale
  CHECK(f.a_free == !o.a);
  CHECK(f.p_free == !o.p);
  return f;
}

}  // namespace

TEST_CASE("exact points give back a, p and v_bl", "[ballistic]") {
  SECTION("a, p and v_bl free") {
    // Off the search grids (v_bl in steps of 0.1 m/s, p of 0.1): the refinement does the work.
    // Measured: 4e-15 (a), 2e-14 (p), 2e-15 (v_bl), rms 8e-13 m/s.
    const RechtIpsonFit f = check_recovery(0.8213, 2.3717, 312.3456);
    CHECK(f.points == kSpeeds.size());
    CHECK(f.bracket.stopped == 3);
    CHECK(f.bracket.perforated == 9);
    CHECK(f.search_lo == 300.0);
    CHECK(f.search_hi == 320.0);
  }
  RechtIpsonOptions o;
  SECTION("p fixed at Recht and Ipson's 2") {
    o.p = 2.0;
    CHECK(check_recovery(0.9, 2.0, 305.4321, o).p == 2.0);  // measured: 1e-16 (a), 0 (v_bl)
  }
  SECTION("a fixed, p free") {
    o.a = 0.75;
    CHECK(check_recovery(0.75, 1.8123, 318.777, o).a == 0.75);  // measured: 1e-14 (p), 9e-16 (v_bl)
  }
  SECTION("p near the ends of its range, v_bl near the ends of its bracket") {
    check_recovery(0.6, 3.9321, 301.2345);  // measured: 8e-15 (p), 1e-15 (v_bl)
    check_recovery(0.95, 1.05, 319.87);     // measured: 4e-15, 2e-15
  }
}

TEST_CASE("noisy points give v_bl within its standard error", "[ballistic]") {
  const double a = 0.8, p = 2.2, limit = 300.0, sigma = 3.0;  // m/s
  // Stopped at 150, 200, 250; perforated from 330: the bracket [250, 330] is wider than the
  // standard error, so the fit and not the bracket decides.
  const std::vector<double> speeds{150, 200, 250, 330, 350, 380, 420, 470, 530, 600, 700, 800, 950};
  std::vector<double> perforated;
  for (double v : speeds)
    if (v > limit) perforated.push_back(v);
  const std::size_t n = speeds.size(), m = perforated.size();

  // The standard error of v_bl from J^T J at the truth.
  Eigen::MatrixXd J(m, 3);
  const std::array<double, 3> truth{a, p, limit};
  for (std::size_t i = 0; i < m; ++i)
    for (int k = 0; k < 3; ++k) {
      auto up = truth, dn = truth;
      const double h = 1e-6 * truth[k];
      up[k] += h;
      dn[k] -= h;
      J(i, k) = (recht_ipson(perforated[i], up[0], up[1], up[2]) - recht_ipson(perforated[i], dn[0], dn[1], dn[2])) /
                (2 * h);
    }
  const Eigen::Matrix3d cov = sigma * sigma * (J.transpose() * J).inverse();
  const double se = std::sqrt(cov(2, 2));
  INFO("standard error of v_bl " << se << " m/s");
  REQUIRE(se < 0.25 * (330.0 - 250.0));  // the bracket does not clip a 4 SE error

  gsl_rng* rng = gsl_rng_alloc(gsl_rng_mt19937);
  gsl_rng_set(rng, 20240613);
  const int draws = 20;
  double sum_err2 = 0.0, sum_rss = 0.0;
  for (int d = 0; d < draws; ++d) {
    auto pts = synthetic(speeds, a, p, limit);
    for (auto& q : pts)
      if (q.residual_speed > 0) q.residual_speed += gsl_ran_gaussian(rng, sigma);
    const RechtIpsonFit f = fit_recht_ipson(pts);
    INFO("draw " << d << ": a " << f.a << " p " << f.p << " v_bl " << f.ballistic_limit << " rms " << f.rms);
    CHECK(std::abs(f.ballistic_limit - limit) < 4 * se);
    sum_err2 += (f.ballistic_limit - limit) * (f.ballistic_limit - limit);
    sum_rss += f.rms * f.rms * double(n);
  }
  gsl_rng_free(rng);
  const double err_ratio = std::sqrt(sum_err2 / draws) / se;
  const double rms_ratio = std::sqrt(sum_rss / (draws * double(m - 3))) / sigma;
  INFO("rms error of v_bl / SE " << err_ratio << ", pooled rms residual / sigma " << rms_ratio);
  CHECK(err_ratio > 0.5);
  CHECK(err_ratio < 1.5);
  CHECK(rms_ratio > 0.8);
  CHECK(rms_ratio < 1.2);
}

TEST_CASE("the bracket: points on one side of the limit, overlapping points", "[ballistic]") {
  SECTION("both sides: the middle and the half-width") {
    const auto pts = synthetic(kSpeeds, 0.8, 2.0, 310.0);
    const BallisticLimit e = ballistic_limit_estimate(pts);
    CHECK(e.ok);
    CHECK(e.ballistic_limit == 310.0);
    CHECK(e.half_width == 10.0);
    CHECK(e.bracket.bracketed());
    CHECK_FALSE(e.bracket.overlap());
  }
  SECTION("only perforations: no lower end, the fit searches down to 0") {
    const auto pts = synthetic({320, 340, 400, 500, 700}, 0.9, 2.0, 280.0);
    const BallisticLimit e = ballistic_limit_estimate(pts);
    CHECK_FALSE(e.ok);
    CHECK(e.bracket.stopped == 0);
    CHECK_FALSE(e.bracket.bracketed());
    CHECK_THAT(e.message, Catch::Contains("every point perforated") && Catch::Contains("320"));
    RechtIpsonOptions o;
    o.p = 2.0;  // v_r² = a² (v_i² − v_bl²) is linear in v_i²: exact points determine v_bl
    const RechtIpsonFit f = fit_recht_ipson(pts, o);
    CHECK_FALSE(f.bracket.bracketed());
    CHECK(f.search_lo == 0.0);
    CHECK(f.search_hi == 320.0);
    CHECK(rel(f.ballistic_limit, 280.0) < 1e-6);
    CHECK(rel(f.a, 0.9) < 1e-6);
  }
  SECTION("no perforation: no estimate, and the fit refuses") {
    const std::vector<BallisticPoint> pts{{100, 0}, {200, 0}, {250, -3}};  // a rebound counts as stopped
    const BallisticLimit e = ballistic_limit_estimate(pts);
    CHECK_FALSE(e.ok);
    CHECK(e.bracket.perforated == 0);
    CHECK(e.bracket.highest_stopped == 250.0);
    CHECK_THAT(e.message, Catch::Contains("no point perforated") && Catch::Contains("250"));
    CHECK_THROWS_WITH(fit_recht_ipson(pts), Catch::Contains("no point perforated"));
  }
  SECTION("a stop above a perforation: flagged, and the fit searches where they disagree") {
    std::vector<BallisticPoint> pts = synthetic(kSpeeds, 0.8, 2.0, 310.0);
    pts.push_back({330.0, 0.0});  // stopped, above the perforation at 320
    const BallisticLimit e = ballistic_limit_estimate(pts);
    CHECK_FALSE(e.ok);
    CHECK(e.bracket.overlap());
    CHECK_THAT(e.message, Catch::Contains("overlap"));
    RechtIpsonOptions o;
    o.p = 2.0;
    const RechtIpsonFit f = fit_recht_ipson(pts, o);
    CHECK(f.search_lo == 320.0);
    CHECK(f.search_hi == 330.0);
    CHECK(f.ballistic_limit >= 320.0);
    CHECK(f.ballistic_limit <= 330.0);  // measured: 330, the upper end (a bound by design, not a tolerance)
  }
  SECTION("a threshold: slow residual speeds count as stopped") {
    const std::vector<BallisticPoint> pts{{200, 0.5}, {300, 1.0}, {400, 150}};
    CHECK(ballistic_bracket(pts, 2.0).stopped == 2);
    CHECK(ballistic_bracket(pts).stopped == 0);
  }
  SECTION("bad input") {
    CHECK_THROWS_WITH(ballistic_bracket({}), Catch::Contains("no points"));
    CHECK_THROWS_WITH(ballistic_bracket({{-1, 0}}), Catch::Contains("negative impact speed"));
    CHECK_THROWS_WITH(ballistic_bracket({{NAN, 0}}), Catch::Contains("not finite"));
    const std::vector<BallisticPoint> two{{100, 0}, {300, 100}, {400, 200}};
    CHECK_THROWS_WITH(fit_recht_ipson(two), Catch::Contains("2 perforated points for 3 free parameters"));
    RechtIpsonOptions o;
    o.p = 2.0;
    CHECK_NOTHROW(fit_recht_ipson(two, o));
    o.p = -1.0;
    CHECK_THROWS_WITH(fit_recht_ipson(two, o), Catch::Contains("positive"));
  }
}
