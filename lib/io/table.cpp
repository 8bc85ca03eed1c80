#include "io/table.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <stdexcept>

#include "core/error.hpp"
#include "io/atomic_output.hpp"

namespace gs::io {

namespace {

// Writes <path>.partial with `body`, then renames it over path; IoError naming the file.
template <class Body>
void write_text_file(const std::string& path, Body body) {
  make_parent_dirs(path);
  const std::string partial = partial_path(path);
  {
    std::ofstream out(partial);
    if (!out) throw IoError(partial + ": cannot create text file");
    try {
      body(out);
    } catch (...) {
      out.close();
      std::remove(partial.c_str());
      throw;
    }
    out.flush();
    if (!out) {
      std::remove(partial.c_str());
      throw IoError(partial + ": write failed (disk full?)");
    }
  }
  durable_rename(partial, path);
}

}  // namespace

void write_text(const std::string& path, const std::string& text) {
  write_text_file(path, [&](std::ofstream& out) { out << text; });
}

void write_tables(const std::string& path, const std::vector<TableBlock>& blocks) {
  // Columns of unequal length are the caller's bug, not a failure to write: refused before
  // any file is made.
  for (const auto& b : blocks)
    for (const auto& c : b.columns)
      if (c.values.size() != b.columns.front().values.size())
        throw std::logic_error(path + ": internal error: table '" + b.title + "' has ragged columns (column " +
                               c.name + ")");
  write_text_file(path, [&](std::ofstream& out) {
    bool first = true;
    for (const auto& b : blocks) {
      if (!first) out << "\n\n";
      first = false;
      std::size_t rows = b.columns.empty() ? 0 : b.columns.front().values.size();
      out << "# " << b.title << "\n# columns:";
      for (const auto& c : b.columns) out << " " << c.name << " [" << c.unit << "]";
      out << "\n";
      char buf[32];
      for (std::size_t r = 0; r < rows; ++r) {
        for (std::size_t k = 0; k < b.columns.size(); ++k) {
          const double v = b.columns[k].values[r];
          if (std::isnan(v)) std::snprintf(buf, sizeof buf, "nan");
          else std::snprintf(buf, sizeof buf, "%.10g", v);
          out << (k ? " " : "") << buf;
        }
        out << "\n";
      }
    }
  });
}

}  // namespace gs::io
