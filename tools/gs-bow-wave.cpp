// gs-bow-wave: the grains heaped against a state's slider, riding on its roof, and the bed
// standing in its way (lib/scene/bow_wave.hpp): one table row per state, in the order given
// (e.g. every segment's final state: the heap through a run).
#include <cstdio>

#include "cli/tool.hpp"
#include "core/error.hpp"
#include "io/table.hpp"
#include "scene/bow_wave.hpp"
#include "scene/state_file.hpp"

namespace {

const char* const kColumns[][2] = {{"t", "s"},           {"slider_x", "m"},     {"slider_theta", "rad"},
                                   {"direction", "1"},   {"face_height", "m"},  {"front_grains", "1"},
                                   {"front_peak", "m"},  {"back_grains", "1"},  {"back_peak", "m"},
                                   {"roof_grains", "1"}, {"surface_ahead", "m"}};

}  // namespace

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-bow-wave",
                     "Measures, in granseis.state files, the grains the slider pushes ahead of it (the "
                     "heap against its leading face: count and highest top above its base), the heap "
                     "behind it, the grains on its roof and the mean height of the bed surface ahead of "
                     "the heap above its base, all in the slider's body frame (docs/scene.md, \"The bow "
                     "wave\"). Writes a text table, one row per state in the order given.");
  std::vector<std::string> inputs;
  std::string out;
  gs::scene::BowWaveOptions o;
  auto& app = tool.app();
  app.add_option("-i,--in", inputs, "granseis.state files with a slider")->required();
  tool.declare("-i", gs::cli::PathRole::input, inputs);
  tool.add_output(out, "text table to write");
  app.add_option("--window", o.window, "a heap's reach beyond a face [m]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--ahead", o.ahead, "surface stretch beyond the heap's window that is averaged [m]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--bin", o.bin, "surface bin width [m]")->check(gs::cli::positive())->capture_default_str();
  return tool.run(argc, argv, [&] {
    o.validate();
    gs::io::TableBlock t;
    for (const auto& c : kColumns) t.columns.push_back({c[0], c[1], {}});
    gs::scene::BowWave w;
    for (const auto& in : inputs) {
      tool.provenance().add_input(in);
      const auto scene = gs::scene::load_state(in, 1);
      if (!scene.info.has_slider)
        throw gs::InputError(in + ": the state has no slider (a gs-pack bed: gs-relax drops one on it)");
      w = gs::scene::measure_bow_wave(scene, o);
      const auto& body = scene.system.body(scene.info.slider_body);
      const double row[] = {scene.system.time(), body.x, body.theta, static_cast<double>(w.direction),
                            w.face_height, static_cast<double>(w.front_grains), w.front_peak,
                            static_cast<double>(w.back_grains), w.back_peak,
                            static_cast<double>(w.roof_grains), w.surface_ahead};
      for (std::size_t k = 0; k < t.columns.size(); ++k) t.columns[k].values.push_back(row[k]);
      if (w.window < o.window || w.ahead < o.ahead)
        tool.warn(in + ": the box is short for --window/--ahead: measured with window " + std::to_string(w.window) +
                  " m, ahead " + std::to_string(w.ahead) + " m");
    }
    char title[160];
    std::snprintf(title, sizeof title,
                  " (window %g m, ahead %g m, bins %g m; heights above the slider's base, in its body frame)",
                  w.window, w.ahead, o.bin);
    t.title = "bow wave of " + (inputs.size() == 1 ? inputs[0] : std::to_string(inputs.size()) + " states, " +
                                                                     inputs.front() + " ... " + inputs.back()) + title;
    gs::io::write_tables(out, {t});
    char line[240];
    std::snprintf(line, sizeof line,
                  "%zu state(s); the last: front heap %zu grains, top %.1f mm above the base (face %.1f mm); "
                  "back %zu; roof %zu; bed ahead %.1f mm above the base -> ",
                  inputs.size(), w.front_grains, 1e3 * w.front_peak, 1e3 * w.face_height, w.back_grains,
                  w.roof_grains, 1e3 * w.surface_ahead);
    tool.note(line + out);
  });
}
