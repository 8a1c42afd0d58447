// Test support: a plain CSV reader (header row, no quoted cells), independent of the code
// under test, for the tests that read history.csv or study.csv back.
#pragma once

#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <vector>

namespace csph::test {

// Each row of the file as a map from column name to cell text.
inline std::vector<std::map<std::string, std::string>> read_csv_rows(const std::string& path) {
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream hs(line);
  for (std::string c; std::getline(hs, c, ',');) names.push_back(c);
  std::vector<std::map<std::string, std::string>> rows;
  while (std::getline(in, line)) {
    std::map<std::string, std::string> row;
    std::stringstream rs(line);
    std::size_t k = 0;
    for (std::string c; k < names.size() && std::getline(rs, c, ',');) row[names[k++]] = c;
    rows.push_back(row);
  }
  return rows;
}

}  // namespace csph::test
