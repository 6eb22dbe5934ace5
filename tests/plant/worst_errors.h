#pragma once

// Test helper: the worst error of each named quantity over a test's cases, printed as a
// "[ measured ]" line when it goes out of scope (the figures the docs quote).

#include <algorithm>
#include <iostream>
#include <map>
#include <string>
#include <utility>

namespace iac::testing {

class WorstErrors {
 public:
  explicit WorstErrors(std::string what) : what_(std::move(what)) {}
  ~WorstErrors() {
    std::cout << "[ measured ] " << what_ << ":";
    for (const auto& [name, error] : worst_) std::cout << " " << name << " " << error << ";";
    std::cout << "\n";
  }
  WorstErrors(const WorstErrors&) = delete;
  WorstErrors& operator=(const WorstErrors&) = delete;
  /// Keeps `error` for `name` if it is the worst so far; returns it.
  double operator()(const std::string& name, double error) {
    worst_[name] = std::max(worst_[name], error);
    return error;
  }

 private:
  std::string what_;
  std::map<std::string, double> worst_;
};

}  // namespace iac::testing
