// gs-bow-wave: the grains heaped against a state's slider, riding on its roof, and the bed
// standing in its way (lib/scene/bow_wave.hpp), as a one-row text table.
#include <cstdio>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "io/table.hpp"
#include "scene/bow_wave.hpp"
#include "scene/state_file.hpp"

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-bow-wave",
                     "Measures, in a granseis.state, the grains the slider pushes ahead of it (the heap "
                     "against its leading face: count and highest top above its base), the heap behind "
                     "it, the grains on its roof and the mean height of the bed surface ahead of the "
                     "heap above its base, all in the slider's body frame (docs/scene.md, \"The bow "
                     "wave\"). Writes a one-row text table.");
  std::string in, out;
  gs::scene::BowWaveOptions o;
  auto& app = tool.app();
  tool.add_input(in, "granseis.state with a slider");
  tool.add_output(out, "text table to write");
  app.add_option("--window", o.window, "a heap's reach beyond a face [m]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--ahead", o.ahead, "surface stretch beyond the heap's window that is averaged [m]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--bin", o.bin, "surface bin width [m]")->check(gs::cli::positive())->capture_default_str();
  return tool.run(argc, argv, [&] {
    o.validate();
    tool.provenance().add_input(in);
    const auto scene = gs::scene::load_state(in, 1);
    if (!scene.info.has_slider)
      throw gs::InputError(in + ": the state has no slider (a gs-pack bed: gs-relax drops one on it)");
    const auto w = gs::scene::measure_bow_wave(scene, o);
    const auto& body = scene.system.body(scene.info.slider_body);
    auto col = [](const char* name, const char* unit, double v) {
      return gs::io::TableColumn{name, unit, {v}};
    };
    gs::io::TableBlock t;
    if (w.window < o.window || w.ahead < o.ahead)
      tool.warn("the box is short for --window/--ahead: measured with window " + std::to_string(w.window) +
                " m, ahead " + std::to_string(w.ahead) + " m");
    char title[160];
    std::snprintf(title, sizeof title,
                  " (window %g m, ahead %g m, bins %g m; heights above the slider's base, in its body frame)",
                  w.window, w.ahead, o.bin);
    t.title = "bow wave of " + in + title;
    t.columns = {col("t", "s", scene.system.time()),
                 col("slider_x", "m", body.x),
                 col("slider_theta", "rad", body.theta),
                 col("direction", "1", w.direction),
                 col("face_height", "m", w.face_height),
                 col("front_grains", "1", static_cast<double>(w.front_grains)),
                 col("front_peak", "m", w.front_peak),
                 col("back_grains", "1", static_cast<double>(w.back_grains)),
                 col("back_peak", "m", w.back_peak),
                 col("roof_grains", "1", static_cast<double>(w.roof_grains)),
                 col("surface_ahead", "m", w.surface_ahead)};
    gs::io::write_tables(out, {t});
    char line[240];
    std::snprintf(line, sizeof line,
                  "front heap %zu grains, top %.1f mm above the base (face %.1f mm); back %zu; roof %zu; "
                  "bed ahead %.1f mm above the base -> ",
                  w.front_grains, 1e3 * w.front_peak, 1e3 * w.face_height, w.back_grains,
                  w.roof_grains, 1e3 * w.surface_ahead);
    tool.note(line + out);
  });
}
