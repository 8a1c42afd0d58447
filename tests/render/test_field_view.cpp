// field_view: field specs (scalar, component, magnitude, von Mises), display units, ranges.
#include <catch2/catch.hpp>

#include <cmath>

#include "render/field_view.h"
#include "render_test_support.h"

using namespace csph;
using namespace csph::render;

TEST_CASE("field specs select scalars", "[render][field]") {
  Snapshot s = test::rectangle(Geometry::axisymmetric, 0.0, 0.2e-3, 0.0, 0.1e-3, 0.1e-3);  // 2 particles
  s.fields[1].data = {3.0, 4.0, 0.0, -1.0, 2.0, 2.0};
  s.fields.push_back({"stress", "Pa", 4, {"rr", "zz", "rz", "tt"}, {1e6, 0, 0, 0, 0, 0, 1e6, 0}});

  auto p = select_field(s, "pressure");
  REQUIRE(p);
  CHECK(p->title == "pressure [MPa]");
  CHECK(p->values.size() == 2);
  auto mag = select_field(s, "velocity");
  REQUIRE(mag);
  CHECK(mag->values[0] == Approx(5.0));
  CHECK(mag->values[1] == Approx(3.0));
  CHECK(mag->title == "|velocity| [m/s]");
  CHECK(select_field(s, "velocity.z")->values[0] == Approx(4.0));  // r,z,theta when unnamed
  CHECK(select_field(s, "velocity.0")->values[1] == Approx(-1.0));
  CHECK(select_field(s, "stress.zz")->values[0] == Approx(0.0));
  CHECK(select_field(s, "stress")->values[0] == Approx(1e6));                   // von Mises, uniaxial
  CHECK(select_field(s, "stress")->values[1] == Approx(std::sqrt(3.0) * 1e6));  // pure shear
  CHECK(select_field(s, "failed")->is_flag);
  CHECK_FALSE(select_field(s, "plastic_strain"));
  CHECK_THROWS_AS(select_field(s, "velocity.w"), std::invalid_argument);
  CHECK_THROWS_AS(select_field(s, "pressure.x"), std::invalid_argument);

  s.geometry = Geometry::plane_strain;
  CHECK(select_field(s, "velocity.y")->values[0] == Approx(4.0));
}

TEST_CASE("ranges, bounds and display units", "[render][field]") {
  CHECK(display_unit("Pa").unit == "MPa");
  CHECK(display_unit("Pa").scale == 1e-6);
  CHECK(display_unit("m/s").unit == "m/s");
  CHECK(display_unit("1").unit == "-");
  CHECK(value_range({1.0, NAN, -2.0, 5.0}) == Range{-2.0, 5.0});
  CHECK_FALSE(value_range({NAN}));
  CHECK(widen({0.0, 10.0}, 0.1) == Range{-1.0, 11.0});
  CHECK(is_degenerate({3.0, 3.0}));
  CHECK(is_degenerate({0.0, 0.0}));
  CHECK_FALSE(is_degenerate({0.0, 1e-9}));

  const Snapshot s = test::rectangle(Geometry::axisymmetric, 1e-3, 2e-3, 0.0, 1e-3, 0.5e-3);
  const Region half = particle_bounds(s, false);
  CHECK(half[0] == Approx(1e-3));
  CHECK(half[1] == Approx(2e-3));
  const Region full = particle_bounds(s, true);
  CHECK(full[0] == Approx(-2e-3));
  CHECK(full[1] == Approx(2e-3));
  CHECK(contains(with_margin(full, 0.1), full));
  CHECK_FALSE(contains(full, with_margin(full, 0.1)));
}

TEST_CASE("colour-bar ticks fall on round numbers", "[render][field]") {
  CHECK(nice_ticks(-185.0, 385.0) == std::vector<double>{-100, 0, 100, 200, 300});
  const auto unit = nice_ticks(0.0, 1.0);
  REQUIRE(unit.size() == 6);
  CHECK(unit[3] == Approx(0.6));
  CHECK(nice_ticks(-420.0, 420.0) == std::vector<double>{-400, -200, 0, 200, 400});
  CHECK(nice_ticks(1.0, 1.0).empty());
}
