// Plain-text tables for plotting (gnuplot, numpy.loadtxt): what the analysis tools write
// beside their HDF5 results.
//
// Format: '#'-prefixed header lines (title, then "# columns: name [unit] ..."), then one
// whitespace-separated row per line, %.10g, NaN written as "nan". Written to <path>.partial
// and renamed when complete, like every granseis output. Several blocks in one file are
// separated by two blank lines (gnuplot's `index`).
#pragma once

#include <string>
#include <vector>

namespace gs::io {

struct TableColumn {
  std::string name;
  std::string unit;  // "1" for dimensionless
  std::vector<double> values;
};

struct TableBlock {
  std::string title;
  std::vector<TableColumn> columns;  // equal lengths
};

void write_tables(const std::string& path, const std::vector<TableBlock>& blocks);
// Any text, written to <path>.partial and renamed when complete (parents created).
void write_text(const std::string& path, const std::string& text);

}  // namespace gs::io
