// gs-info: prints any granseis file's schema, provenance, datasets (shapes, units) and a
// summary of its domain data.
#include <iostream>

#include "cli/tool.hpp"
#include "io/describe.hpp"

int main(int argc, char** argv) {
  gs::cli::Tool tool("gs-info", "Describe a granseis HDF5 file: schema, provenance, datasets, summary.");
  std::vector<std::string> files;
  tool.app().add_option("files", files, "HDF5 files to describe")->required();
  return tool.run(argc, argv, [&] {
    for (const auto& f : files) {
      gs::io::describe(gs::io::File::open(f, gs::io::Mode::read), std::cout);
    }
  });
}
