#include "io/run_identity.hpp"

#include <cstdio>
#include <cstdlib>
#include <sstream>

namespace gs::io {

static std::string normalised(std::string v) {
  if (v.size() >= 2 && v.front() == '"' && v.back() == '"') v = v.substr(1, v.size() - 2);
  if (v.empty()) return v;
  char* end = nullptr;
  const double d = std::strtod(v.c_str(), &end);
  if (end && *end == '\0') {
    // The shortest form that reads back as the same double (0.003, not 0.0030000000000000001).
    char buf[40];
    for (int digits = 1; digits <= 17; ++digits) {
      std::snprintf(buf, sizeof buf, "%.*g", digits, d);
      if (std::strtod(buf, nullptr) == d) break;
    }
    return buf;
  }
  return v;
}

std::map<std::string, std::string> parse_config_text(const std::string& text) {
  std::map<std::string, std::string> kv;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);) {
    const std::size_t eq = line.find('=');
    if (eq == std::string::npos || line[0] == '#' || line[0] == '[') continue;
    kv[line.substr(0, eq)] = normalised(line.substr(eq + 1));
  }
  return kv;
}

static std::string shown(const std::string& v) { return v.empty() ? "(unset)" : v; }

IdentityCheck compare_run_identity(const Provenance& recorded, const Provenance& now,
                                   const std::set<std::string>& may_change,
                                   const std::set<std::string>& input_keys) {
  IdentityCheck c;
  if (recorded.tool != now.tool) {
    c.mismatch = "written by " + recorded.tool + ", not " + now.tool;
    return c;
  }
  if (recorded.version != now.version) {
    c.mismatch = "written by granseis " + recorded.version + ", this is " + now.version +
                 " (a continuation would not be bit-identical)";
    return c;
  }
  if (!recorded.binary_sha256.empty() && !now.binary_sha256.empty() && recorded.binary_sha256 != now.binary_sha256) {
    c.mismatch = "written by another build of granseis (binary SHA-256 " + recorded.binary_sha256.substr(0, 12) +
                 "..., this one " + now.binary_sha256.substr(0, 12) + "...): a continuation would not be bit-identical";
    return c;
  }
  const auto was = parse_config_text(recorded.config_text);
  const auto is = parse_config_text(now.config_text);
  std::set<std::string> keys;
  for (const auto& [k, v] : was) keys.insert(k);
  for (const auto& [k, v] : is) keys.insert(k);
  std::string differ;
  for (const auto& k : keys) {
    if (input_keys.count(k)) continue;
    const auto a = was.find(k), b = is.find(k);
    const std::string va = a == was.end() ? "" : a->second, vb = b == is.end() ? "" : b->second;
    if (va == vb) continue;
    if (may_change.count(k)) {
      c.changed.push_back("--" + k + " " + shown(vb) + " (was " + shown(va) + ")");
    } else {
      differ += (differ.empty() ? "" : ", ") + ("--" + k + " " + shown(va) + " (now " + shown(vb) + ")");
    }
  }
  if (!differ.empty()) {
    c.mismatch = "the run was started with " + differ;
    return c;
  }
  for (std::size_t k = 0; k < now.inputs.size(); ++k) {
    if (k >= recorded.inputs.size()) {
      c.mismatch = "the run was started without input " + now.inputs[k].path;
      return c;
    }
    if (now.inputs[k].sha256 != recorded.inputs[k].sha256) {
      c.mismatch = "input " + now.inputs[k].path + " has changed since the run started from " +
                   recorded.inputs[k].path + " (SHA-256 " + recorded.inputs[k].sha256.substr(0, 12) + "..., now " +
                   now.inputs[k].sha256.substr(0, 12) + "...)";
      return c;
    }
  }
  return c;
}

}  // namespace gs::io
