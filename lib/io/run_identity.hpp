// What a checkpointed run depends on, and whether the present invocation is the same run.
//
// A checkpoint's /provenance records the run it belongs to: the tool's version, the
// effective configuration (every option, defaults included, as TOML text: io/provenance.hpp)
// and the SHA-256 of each input. A resume is the same run only if the binary is the same
// version, every option that shapes the result has its recorded value (compared as numbers
// where both parse as numbers, so 3e-3 = 0.003), and an input given again has the recorded
// content. Options that only change how the run is carried out (threads, progress, checkpoint
// cadence, where the final state goes) may differ: they are applied, and listed.
#pragma once

#include <map>
#include <set>
#include <string>
#include <vector>

#include "io/provenance.hpp"

namespace gs::io {

// "key=value" lines (CLI11's config_to_str) -> key -> value, quotes removed, numbers in the
// shortest form that reads back as the same double.
std::map<std::string, std::string> parse_config_text(const std::string& text);

struct IdentityCheck {
  std::string mismatch;              // empty: the same run; else one line saying what differs
  std::vector<std::string> changed;  // options that may change and did: "--threads 2 (was 1)"
};

// `recorded`: the checkpoint's provenance; `now`: the present invocation's (config_text and
// version set; inputs as given now, hashed, may be empty). `may_change`: option names (no
// dashes) whose values may differ; `input_keys`: options naming inputs, compared by content
// (the inputs' hashes, in order) rather than by path.
IdentityCheck compare_run_identity(const Provenance& recorded, const Provenance& now,
                                   const std::set<std::string>& may_change,
                                   const std::set<std::string>& input_keys);

}  // namespace gs::io
