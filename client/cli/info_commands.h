#pragma once

// `sherlock annotators` and `sherlock snapshot`: what a running sherlockd is made of and what it
// sees, over DDS.

#include <chrono>
#include <cstdint>
#include <optional>
#include <ostream>
#include <string>

#include "sherlock/annotators.h"

namespace sherlock::cli {

struct InfoCommandOptions {
  bool json = false;
  std::chrono::milliseconds timeout{5000};
  std::optional<uint32_t> domain;
  std::string name;    // annotators: only this annotator, with its parameters
  std::string output;  // snapshot: the PNG file to write
};

/// `sherlock annotators`: the daemon's registry as a table (one line per annotator: kind,
/// continuous or on demand, cost, inputs, outputs with their value domains) or JSON; with a
/// name, that annotator's whole descriptor. Exit 0, 2 for an unknown name, 3 without a daemon.
int RunAnnotatorsCommand(const InfoCommandOptions& options, std::ostream& out, std::ostream& err);

/// `sherlock snapshot -o FILE`: writes the latest analysed frame with its hypotheses drawn as PNG
/// and prints one line saying what it wrote. Exit 0, 1 when no frame was analysed yet, 2 when
/// the file cannot be written, 3 without a daemon.
int RunSnapshotCommand(const InfoCommandOptions& options, std::ostream& out, std::ostream& err);

std::string FormatAnnotatorTable(const client::AnnotatorCatalog& catalog);
std::string FormatAnnotatorDetail(const client::AnnotatorInfo& annotator);
std::string FormatAnnotatorsJson(const client::AnnotatorCatalog& catalog);

}  // namespace sherlock::cli
