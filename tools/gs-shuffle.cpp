// gs-shuffle: the paper's null model, an ensemble of K shuffled catalogs.
#include "cli/tool.hpp"
#include "io/output.hpp"
#include "io/schemas.hpp"
#include "seismic/catalog_file.hpp"
#include "seismic/shuffle.hpp"

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-shuffle",
                     "Shuffled catalogs (the null model): sizes permuted, (T, tau_w) permuted "
                     "together so inter-occurrence times keep their distribution; within each "
                     "replica. Member k uses a seed derived from --seed and k.");
  std::string in, out;
  std::uint64_t seed = 1;
  std::size_t count = 100;
  tool.add_input(in, "granseis.catalog file");
  tool.add_output(out, "granseis.shuffles file to write");
  tool.add_seed(seed);
  tool.app().add_option("-k,--count", count, "number of shuffles K")->check(CLI::Range(1ul, 100000ul))->capture_default_str();
  return tool.run(argc, argv, [&] {
    auto& prov = tool.provenance();
    prov.add_input(in);
    prov.set_seed(seed);
    const auto catalog = gs::seismic::load_catalog(in);
    if (catalog.count() < 2) throw gs::InputError(in + ": /events: fewer than 2 events, nothing to shuffle");
    // Generated and written one member at a time: memory is one catalog, whatever K is.
    const gs::seismic::ShuffledEnsemble shuffles(catalog, seed, count);
    gs::io::write_output(out, gs::io::kShufflesSchema, prov,
                         [&](gs::io::File& f) { gs::seismic::write_shuffles(f, shuffles); });
    tool.note(std::to_string(count) + " shuffles of " + std::to_string(catalog.count()) + " events -> " + out);
  });
}
