// libFuzzer harness: the HDF5 readers the tools use, fed a fuzzed file.
//
// The input bytes are written to a temporary file, which then goes through what the
// analysis tools do with an input: gs::io::describe (gs-info), load_catalog (gs-shuffle),
// load_shuffles, extract_catalog (gs-events: require_schema + ColumnReader streaming), and
// every /series column through ColumnReader.
//
// Promise checked: each reader returns or throws gs::Error (which the tool frame turns into
// a one-line message and exit 2); any other exception, a crash, a sanitizer report or a hang
// is a finding. Messages must be one line.
#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <functional>
#include <sstream>
#include <string>
#include <vector>

#include "core/error.hpp"
#include "io/describe.hpp"
#include "io/hdf5.hpp"
#include "io/schemas.hpp"
#include "seismic/catalog_file.hpp"
#include "seismic/series_events.hpp"

namespace {

const std::string& input_path() {
  static const std::string p = "/tmp/gs-fuzz-hdf5-" + std::to_string(::getpid()) + ".h5";
  return p;
}

[[noreturn]] void finding(const char* stage, const std::string& what) {
  std::fprintf(stderr, "FINDING in %s: %s\n", stage, what.c_str());
  std::abort();
}

// Runs one reader; gs::Error is the expected way to fail.
void expect_clean(const char* stage, const std::function<void()>& f) {
  try {
    f();
  } catch (const gs::Error& e) {
    const std::string m = e.what();
    if (m.empty() || m.find('\n') != std::string::npos) finding(stage, "message is not one line: " + m);
  } catch (const std::exception& e) {
    finding(stage, std::string("non-gs exception ") + typeid(e).name() + ": " + e.what());
  }
}

// Series larger than this are only read in part: reading a declared 10^12-sample column of
// fill values is slow, not wrong, and would only report as a timeout.
constexpr std::size_t kMaxStreamed = std::size_t{1} << 16;

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  {
    std::FILE* f = std::fopen(input_path().c_str(), "wb");
    if (!f) std::abort();
    std::fwrite(data, 1, size, f);
    std::fclose(f);
  }
  const std::string& p = input_path();
  expect_clean("describe", [&] {
    std::ostringstream out;
    gs::io::describe(gs::io::File::open(p, gs::io::Mode::read), out);
  });
  expect_clean("load_catalog", [&] { gs::seismic::load_catalog(p); });
  expect_clean("load_shuffles", [&] { gs::seismic::load_shuffles(p); });
  expect_clean("series columns", [&] {
    const auto f = gs::io::File::open(p, gs::io::Mode::read);
    gs::io::require_schema(f, gs::io::kSeriesSchema);
    std::size_t longest = 0;
    for (const auto& c : gs::io::kSeriesColumns) {
      const std::string name = std::string("/series/") + c.name;
      if (!f.is_dataset(name)) continue;
      f.unit(name);
      const gs::io::ColumnReader r(f, name);
      longest = std::max(longest, r.size());
      std::vector<double> buf;
      for (std::size_t off = 0; off < std::min(r.size(), kMaxStreamed); off += 1000) r.read(off, 1000, buf);
    }
    if (longest <= kMaxStreamed) {
      gs::seismic::EventOptions o;
      gs::seismic::extract_catalog({{p}}, o, 257);
    }
  });
  return 0;
}
