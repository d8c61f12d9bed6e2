#pragma once

#include <Eigen/Core>
#include <string>
#include <unordered_map>
#include <vector>

#include "engine/base/result.h"
#include "engine/query/ast.h"
#include "kb/knowledge_base.h"
#include "kb/matching/candidate_object.h"

namespace sherlock::kb {

/// One attribute of a description held against one object.
struct AttributeCheck {
  std::string attribute;  // "color", "type", "location", ...; "not color" when negated
  bool passed = false;
  std::string wanted;  // "red", "Food", ">= 0.002 m^3"
  std::string had;     // "green (0.80)", "KnusperHonig", "nothing annotated"
  double confidence = 1.0;
};

/// How one object fared against a description.
struct ObjectMatch {
  std::string id;
  size_t index = 0;         // into the candidate list
  double confidence = 1.0;  // product of the checks' confidences
  std::vector<AttributeCheck> checks;
  size_t failures() const;
};

/// The objects that satisfy a description, best first; when there are none, the nearest
/// candidates (fewest failed checks) and what failed for them.
struct MatchResult {
  std::vector<ObjectMatch> matches;
  std::vector<ObjectMatch> nearest;
  /// "no object matches: #h2: color wanted red, had green (0.80); ..." or the match ids.
  std::string Explain() const;
};

/// Where the relations (in front of, left of, ...) are seen from, in the world frame (z up).
struct MatchOptions {
  Eigen::Vector3d viewer_W = Eigen::Vector3d::Zero();
  double near_m = 0.3;           // `near`: centres closer than this
  double on_tolerance_m = 0.05;  // `on`: bottom of A this close to the top of B
  double min_share = 0.25;       // a colour (or other) value below the best counts from here
  double tolerance = 0.1;        // a plain number matches within this relative tolerance
  size_t nearest_count = 3;
};

/// Decides which candidate objects satisfy a query description: colour, shape, size and other
/// symbols as annotated (with confidences; cylinder satisfies round through the ontology),
/// type and class through the reasoner, quantities with units and comparisons, location against
/// the semantic-map region and relations to other candidates (on, in, near, in front of,
/// behind, left of, right of, under), contains (nothing, or objects matching descriptions),
/// part-of, obj-part, negation, and the determiner `the` (exactly one, else kFailedPrecondition
/// listing the candidates). Numbers of the wrong dimension are kInvalidArgument.
/// Thread-safety: const; Match() may run concurrently.
class Matcher {
 public:
  /// REQUIRES: `kb` outlives the matcher.
  explicit Matcher(const KnowledgeBase& kb, MatchOptions options = {});

  /// Matches `description` against `candidates`; relations refer to other candidates.
  Result<MatchResult> Match(const query::Description& description,
                            const std::vector<CandidateObject>& candidates) const;

 private:
  friend class MatchRun;
  const KnowledgeBase& kb_;
  MatchOptions options_;
};

}  // namespace sherlock::kb
