// gs-shuffle: a null model, an ensemble of K shuffled catalogs (the paper's or whole events).
#include "cli/tool.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "seismic/catalog_file.hpp"
#include "seismic/shuffle.hpp"

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-shuffle",
                     "Shuffled catalogs (the null model), within each replica. --model paper: "
                     "sizes permuted, (T, tau_w) permuted together so inter-occurrence times "
                     "keep their distribution (the paper's figures). --model whole-event: events "
                     "(S, T, peak) permuted whole, rest times tau_w as their own sequence (the "
                     "null hypothesis of independent events; docs/null-models.md). Member k uses "
                     "a seed derived from --seed and k. --block B keeps every permutation inside B-second "
                     "blocks (a null model for a rate that drifts).");
  std::string in, out;
  std::uint64_t seed = 1;
  std::size_t count = 100;
  std::string model = "paper";
  tool.add_input(in, "granseis.catalog file");
  tool.add_output(out, "granseis.shuffles file to write");
  tool.add_seed(seed);
  tool.app().add_option("-k,--count", count, "number of shuffles K")->check(CLI::Range(1ul, 100000ul))->capture_default_str();
  double block = 0;
  tool.app().add_option("--model", model, "null model: paper or whole-event")->check(CLI::IsMember({"paper", "whole-event", "whole_event"}))->capture_default_str();
  tool.app().add_option("--block", block, "permute only within blocks of this length [s] of each replica (events by onset; keeps the rate on longer scales; 0: whole replicas)")->check(gs::cli::finite_range(0, 1e12))->capture_default_str();
  return tool.run(argc, argv, [&] {
    auto& prov = tool.provenance();
    prov.add_input(in);
    prov.set_seed(seed);
    const auto catalog = gs::seismic::load_catalog(in);
    if (catalog.count() < 2) throw gs::InputError(in + ": /events: fewer than 2 events, nothing to shuffle");
    // Generated and written one member at a time: memory is one catalog, whatever K is.
    const gs::seismic::ShuffledEnsemble shuffles(catalog, seed, count, gs::seismic::parse_null_model(model), block);
    gs::io::write_output(out, gs::io::kShufflesSchema, prov,
                         [&](gs::io::File& f) { gs::seismic::write_shuffles(f, shuffles); });
    tool.note(std::to_string(count) + " shuffles (" + model + ") of " + std::to_string(catalog.count()) + " events -> " + out);
  });
}
