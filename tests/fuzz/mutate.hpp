// Seeded mutations of STEP, IGES and BREP files, of the kinds that crash or
// hang OCCT's readers: dangling and self references, a reference where a
// number belongs, deep nesting, truncation, wrong counts and indices, NaN
// and huge numbers, binary garbage. Used by demold-fuzz (the benchmark) and
// test_fuzz (a fast subset in the test suite).
#pragma once

#include <cstdint>
#include <random>
#include <string>
#include <vector>

namespace demold::fuzz {

enum class Mutation {
  kDeleteLine,          ///< an entity or record disappears: dangling refs
  kSelfReference,       ///< an entity refers to itself
  kReferenceForNumber,  ///< a number becomes a reference (#N)
  kDeepNesting,         ///< 200 000 nested parentheses
  kTruncate,            ///< the file ends early (bytes, or its last 40 lines)
  kBadCount,            ///< an integer becomes 999999999, -1 or 0
  kNanNumber,           ///< reals become NaN, inf or 1e308
  kGarbage,             ///< a span overwritten by random bytes
  kSwapLines,           ///< two lines change places
  kBitFlips,            ///< a few bytes flipped
};

/// Every mutation, in enum order.
const std::vector<Mutation>& all_mutations();

/// "delete_line", "self_reference", ...
const char* mutation_name(Mutation m);

/// `text` (a file of `format`: "step", "iges" or "brep") mutated by `m`,
/// deterministically for a given `rng` state.
std::string mutate(const std::string& text, const std::string& format,
                   Mutation m, std::mt19937_64& rng);

/// "step", "iges", "brep" by the path's extension (any case), else "".
std::string format_of(const std::string& path);

}  // namespace demold::fuzz
