// gs-pack: the initial bed — N disks placed at random without overlap above a floor (flat wall
// or a row of frozen grains).
#include <cstdio>

#include "cli/tool.hpp"
#include "scene/bed.hpp"
#include "scene/renumber.hpp"
#include "scene/state_file.hpp"

namespace {
// The eight coefficients of one column of the paper's table, as --<prefix>-<name> options.
void add_material(CLI::App& app, const std::string& prefix, gs::dem::PairMaterial& m,
                  const std::string& what) {
  const struct { const char* name; double gs::dem::PairMaterial::*field; const char* unit; } f[] = {
      {"kn", &gs::dem::PairMaterial::k_n, "N/m^2"},       {"eta-n0", &gs::dem::PairMaterial::eta_n0, "1/(m s)"},
      {"kt", &gs::dem::PairMaterial::k_t, "N/m"},         {"x-gammat", &gs::dem::PairMaterial::x_gammat, "-"},
      {"mu-t", &gs::dem::PairMaterial::mu_t, "-"},        {"kr", &gs::dem::PairMaterial::k_r, "N/m"},
      {"gamma-r", &gs::dem::PairMaterial::gamma_r, "kg/s"}, {"mu-r", &gs::dem::PairMaterial::mu_r, "-"}};
  for (const auto& c : f)
    app.add_option("--" + prefix + "-" + c.name, m.*c.field, what + " " + c.name + " [" + c.unit + "]")
        ->check(gs::cli::finite_range(0, 1e300))->capture_default_str()->group("Materials");
}
}  // namespace

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-pack",
                     "Packs the substrate: N disks of the chosen size distribution placed at random "
                     "without overlap in x in [0, L) (periodic), fill-fraction L high, above the floor: "
                     "flat (line wall at y = 0) or frozen-grains (a row of frozen grains of the same "
                     "size distribution, over the wall). Writes a granseis.state at rest.");
  std::string out, dist = "bi", damping = "stable", inertia = "sphere";
  gs::scene::BedSpec spec;
  auto& app = tool.app();
  tool.add_output(out, "granseis.state file to write");
  tool.add_seed(spec.seed);
  app.add_option("--grains", spec.n, "number of disks N")->check(CLI::Range(1ul, 100000000ul))->capture_default_str();
  app.add_option("--distribution", dist, "mono | bi | poly")->check(CLI::IsMember({"mono", "bi", "poly"}))->capture_default_str();
  app.add_option("--radius", spec.sizes.radius, "mono: R; bi: R_b [m]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--size-ratio", spec.sizes.size_ratio, "bi: R_b/R_s")->check(gs::cli::finite_range(1, 100))->capture_default_str();
  app.add_option("--number-ratio", spec.sizes.number_ratio, "bi: N_b/N_s")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--r-min", spec.sizes.r_min, "poly: R_min [m]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--r-max", spec.sizes.r_max, "poly: R_max [m]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--dr", spec.sizes.dr, "poly: species step dR [m]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--density", spec.density, "grain density [kg/m^3]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--length", spec.length, "box length L [m]")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--fill-fraction", spec.fill_fraction, "fill height / L")->check(gs::cli::finite_range(1e-3, 100))->capture_default_str();
  app.add_option("--gravity", spec.gravity, "|g| [m/s^2], along -y")->check(gs::cli::positive())->capture_default_str();
  app.add_option("--floor", spec.floor, "floor: flat (line wall at y = 0) | frozen-grains (rough: one row of frozen grains of the bed's size distribution above the wall)")->check(CLI::IsMember({"flat", "frozen-grains"}))->capture_default_str();
  app.add_option("--damping", damping, "contact-law damping mode: stable | stable-implicit-walls | exact")->check(CLI::IsMember({"stable", "stable-implicit-walls", "exact"}))->capture_default_str();
  app.add_option("--stable-safety", spec.stable_safety, "stable mode's safety factor")->check(gs::cli::finite_range(1, 1e6))->capture_default_str();
  app.add_option("--inertia", inertia, "grain inertia: sphere (0.4 m R^2, LAMMPS) | disc")->check(CLI::IsMember({"sphere", "disc"}))->capture_default_str();
  app.add_option("--dt-factor", spec.dt_factor, "dt = dt-factor / omega_n")->check(gs::cli::finite_range(1e-6, 0.5))->capture_default_str();
  app.add_option("--max-overlap", spec.max_overlap_fraction, "abort if an overlap exceeds this x min radius")->check(gs::cli::finite_range(1e-3, 1))->capture_default_str();
  add_material(app, "substrate", spec.substrate, "substrate/substrate");
  add_material(app, "slider", spec.slider, "slider/substrate");
  return tool.run(argc, argv, [&] {
    spec.sizes.kind = gs::scene::size_kind_from_string(dist);
    spec.damping = gs::dem::damping_mode_from_string(damping);
    spec.inertia = gs::dem::inertia_convention_from_string(inertia);
    tool.provenance().set_seed(spec.seed);
    auto scene = gs::scene::make_bed(spec);
    // Written in spatial order (gs-pack places grains in a shuffled order; scene/renumber.hpp).
    gs::scene::renumber_spatially(scene);
    gs::scene::save_state(out, scene, tool.provenance());
    char line[160];
    const std::size_t frozen = gs::scene::frozen_count(scene.system.particles());
    std::snprintf(line, sizeof line, "%zu grains (%s) in %.3g x %.3g m on a %s floor%s -> %s", spec.n,
                  dist.c_str(), spec.length, spec.fill_fraction * spec.length, spec.floor.c_str(),
                  frozen ? (" of " + std::to_string(frozen) + " frozen grains").c_str() : "", out.c_str());
    tool.note(line);
    for (const auto& l : scene.info.timescales.describe()) tool.note("estimate: " + l);
    for (const auto& l : gs::scene::describe_friction_loss(spec, scene.info.r_small)) tool.note("estimate: " + l);
  });
}
