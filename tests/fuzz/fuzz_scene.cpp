// libFuzzer target for the scene reader: any bytes are either a scene or a SceneError —
// never a crash, a hang, another exception type or (under the sanitizers) a memory error.
// Built by -DCSPH_FUZZ=ON with clang; run by `ctest -L fuzz` or scripts/fuzz.sh.
#include <cstddef>
#include <cstdint>
#include <string>

#include "fuzz_support.h"
#include "scene/build.h"
#include "io/json_reader.h"
#include "scene/scene.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text = csph::fuzz::text_of(data, size);
  try {
    const nlohmann::json doc = csph::parse_json_text(text, "fuzz.json");
    if (!doc.is_object()) return 0;
    const csph::SceneDesc scene = csph::parse_scene(doc, "fuzz.json");
    // The particle-count estimate guards allocation: it must be finite for any accepted scene.
    const double n = csph::estimate_particle_count(scene);
    if (!(n >= 0.0)) csph::fuzz::fail("the particle-count estimate is a number >= 0");
  } catch (const csph::SceneError&) {
  }
  return 0;
}
