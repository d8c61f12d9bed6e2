#pragma once

// Small annotators with observable behaviour, for the registry, pipeline and executor tests.

#include <atomic>
#include <string>

#include "engine/annotator/registry.h"
#include "engine/cas/annotation.h"

namespace sherlock::testing {

/// An annotation naming the annotator that wrote it.
struct MarkX final : AnnotationOf<MarkX> {
  static constexpr std::string_view kTypeName = "TestMarkX";
  std::string by;
  FieldList Fields() const override { return {{"by", by}}; }
};
struct MarkY final : AnnotationOf<MarkY> {
  static constexpr std::string_view kTypeName = "TestMarkY";
  std::string by;
  FieldList Fields() const override { return {{"by", by}}; }
};

/// How many test annotators were constructed (to show descriptors need none).
extern std::atomic<int> constructions;

/// Registers the test types and returns a registry of: Generator (adds `count` hypotheses),
/// MarkerX / MarkerY (annotate every hypothesis), NeedsX (reads TestMarkX), Thrower (throws),
/// Sleeper (loops until told to stop), SleepingGenerator (adds a hypothesis, then sleeps as
/// Sleeper does), BarrierX / BarrierY (each waits for the other, 5 s at
/// most), and FrameLevel (writes the view "test_view").
const Registry& TestRegistry();

/// Resets the barrier shared by BarrierX and BarrierY.
void ResetBarrier();

/// Whether the last Sleeper saw its stop token.
extern std::atomic<bool> sleeper_was_stopped;
/// Makes Sleeper return at once (an annotator back within its budget).
extern std::atomic<bool> sleeper_returns_at_once;
/// How many times a Sleeper has started to run.
extern std::atomic<int> sleeper_starts;

}  // namespace sherlock::testing
