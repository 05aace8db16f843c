// tests/support/triangle_files.hpp — for the `ccm tri` tests: the command line, writing an input
// file, and reading the records of an output file (Triangle's .node/.ele/.poly/.area formats:
// whitespace-separated numbers, '#' to the end of a line is a comment). Header-only.
// SPDX-License-Identifier: MIT
#pragma once

#include "support/run_command.hpp"

#include <fstream>
#include <sstream>
#include <string>
#include <vector>

namespace ccm_test {

// Triangle's example box.poly (its .poly file format page): a 3x3 square with one marked vertex,
// one marked segment on its left side, and a square hole with one marked segment.
inline const char* const kTriangleBox =
    "8 2 0 1\n"
    " 1   0 0   0\n 2   0 3   0\n 3   3 0   0\n 4   3 3   33\n"
    " 5   1 1   0\n 6   1 2   0\n 7   2 1   0\n 8   2 2   0\n"
    "5 1\n"
    " 1   1 2   5\n 2   5 7   0\n 3   7 8   0\n 4   8 6   10\n 5   6 5   0\n"
    "1\n 1   1.5 1.5\n";

#ifdef CCM_EXE
/// `ccm tri ARGS`, quoted for the shell.
inline std::string tri(const std::string& args) { return shell_quote(CCM_EXE) + " tri " + args; }
#endif

inline void write(const std::string& path, const std::string& text) {
    std::ofstream(path, std::ios::binary) << text;
}

/// The records of a Triangle file after its header line (stored in *header when given), as numbers.
inline std::vector<std::vector<double>> records(const std::string& path,
                                                std::vector<double>* header = nullptr) {
    std::ifstream in(path);
    std::vector<std::vector<double>> out;
    std::string line;
    bool first = true;
    while (std::getline(in, line)) {
        line = line.substr(0, line.find('#'));
        std::istringstream ls(line);
        std::vector<double> row;
        double v;
        while (ls >> v) row.push_back(v);
        if (row.empty()) continue;
        if (first) {
            if (header) *header = row;
            first = false;
            continue;
        }
        out.push_back(row);
    }
    return out;
}

}  // namespace ccm_test
