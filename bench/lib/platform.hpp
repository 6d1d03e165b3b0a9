#pragma once
// The build facts every bench document records in `config.build`: compiler, standard
// library, OMPL and Eigen versions, build type and flags, the instruction set the code was
// compiled for, and whether sanitizers were on. They say which platform a result holds on
// (the golden regression documents in tests/golden/ are pinned to one).
//
// `provenance` (docs/json-schema.md#provenance): where a document came from, at the top of
// every document the suite writes: the git commit and dirty flag of the build, compiler,
// flags and vector width, library versions, core count, date and the producing tool.
#include <string>

#include <nlohmann/json.hpp>

namespace uavvlc {

nlohmann::json build_info_json();

// The vector instruction set the build's code uses, from the compiler's predefined macros
// (__AVX512F__, __AVX2__, ...): {"isa": "AVX-512", "bits": 512}.
nlohmann::json vector_width_json();

// This binary's provenance; `producer` names the tool ("bench_all", "bench_all merge", ...).
nlohmann::json provenance_json(const std::string& producer);

// The part of a provenance that says which code made the numbers: commit, dirty flag, build
// and libraries (not the date, the host or the producer). Documents whose identities differ
// were made by different builds. A document without provenance has the identity null.
nlohmann::json provenance_identity(const nlohmann::json& document);

}  // namespace uavvlc
