// A first pass over a YAML text's events that stops the parser where it no longer advances, for
// the readers of YAML files (dive files, Yeadon measurement files).
#pragma once

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <string>

namespace salto::detail {

/// yaml-cpp 0.7 emits nodes without end for a ',' outside a flow collection (a file that is just
/// "," or "[a], b"). Every event consumes input, at worst a few per byte (an empty "?" entry is
/// four), so a budget of 8 per byte is never reached by a real file: past it, Exceeded is
/// thrown with the position reached.
class EventBudget : public YAML::EventHandler {
 public:
  struct Exceeded {
    YAML::Mark mark;
  };
  explicit EventBudget(size_t bytes) : left_(8 * bytes + 64) {}
  void OnDocumentStart(const YAML::Mark& m) override { Spend(m); }
  void OnDocumentEnd() override {}
  void OnNull(const YAML::Mark& m, YAML::anchor_t) override { Spend(m); }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override { Spend(m); }
  void OnScalar(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                const std::string&) override {
    Spend(m);
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                       YAML::EmitterStyle::value) override {
    Spend(m);
  }
  void OnSequenceEnd() override {}
  void OnMapStart(const YAML::Mark& m, const std::string&, YAML::anchor_t,
                  YAML::EmitterStyle::value) override {
    Spend(m);
  }
  void OnMapEnd() override {}

 private:
  void Spend(const YAML::Mark& m) {
    if (left_ == 0) throw Exceeded{m};
    --left_;
  }
  size_t left_;
};

}  // namespace salto::detail
