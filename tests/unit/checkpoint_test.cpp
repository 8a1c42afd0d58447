// The checkpoint container (src/io/checkpoint.h): records round-trip byte for byte; a file cut
// short, a flipped byte, a foreign version or a wrong record size is refused with a reason.
#include <catch2/catch.hpp>
#include <cstring>

#include "io/checkpoint.h"

using namespace csph;

namespace {

CheckpointData sample() {
  CheckpointData d;
  d.put_value("step", std::int64_t(1234567));
  d.put_value("time", 1.0 / 3.0);
  d.put_array("x", std::vector<Vec2>{Vec2(1e-3, -2e-3), Vec2(0.1, 0.2)});
  d.put_array("flags", std::vector<unsigned char>{0, 1, 1});
  d.put("scene", "{\"name\": \"x\"}");
  return d;
}

std::string refusal(const std::string& bytes) {
  try {
    decode_checkpoint(bytes);
  } catch (const CheckpointError& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST_CASE("checkpoint records round-trip exactly", "[unit][checkpoint]") {
  const CheckpointData back = decode_checkpoint(encode_checkpoint(sample()));
  CHECK(back.get_value<std::int64_t>("step") == 1234567);
  CHECK(back.get_value<double>("time") == 1.0 / 3.0);  // bit-exact, not approximately
  std::vector<Vec2> x;
  back.get_array("x", x, 2);
  CHECK(x[1] == Vec2(0.1, 0.2));
  CHECK(back.get("scene") == "{\"name\": \"x\"}");
  CHECK(back.records() == sample().records());
}

TEST_CASE("a damaged checkpoint is refused with its reason", "[unit][checkpoint]") {
  const std::string good = encode_checkpoint(sample());
  std::string flipped = good;
  flipped[good.size() / 2] ^= 0x01;
  CHECK_THAT(refusal(flipped), Catch::Contains("checksum"));
  CHECK_THAT(refusal(good.substr(0, good.size() - 3)), Catch::Contains("truncated"));
  CHECK_THAT(refusal(good.substr(0, 10)), Catch::Contains("too short"));
  CHECK_THAT(refusal("XXXX" + good.substr(4)), Catch::Contains("magic"));
  // Another version, with a checksum that matches it: refused for the version.
  std::string v2 = good.substr(0, good.size() - 16);
  const std::uint32_t version = kCheckpointVersion + 1;
  std::memcpy(&v2[8], &version, 4);
  const std::uint64_t sum = fnv1a64(v2.data(), v2.size());
  v2.append(reinterpret_cast<const char*>(&sum), 8);
  v2 += good.substr(good.size() - 8);
  CHECK_THAT(refusal(v2), Catch::Contains("format version"));
  // A record of the wrong size for what is asked of it.
  std::vector<Vec2> x;
  CHECK_THROWS_AS(decode_checkpoint(good).get_array("x", x, 3), CheckpointError);
  CHECK_THROWS_AS(decode_checkpoint(good).get("missing"), CheckpointError);
}
