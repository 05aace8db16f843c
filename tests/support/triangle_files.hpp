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
