#pragma once
// `bench_all merge OUT IN...`: combines the documents of the shards of one sweep
// (--shard 1/N .. N/N) into the document the unsharded run writes. The cells are
// rebuilt from the shards' common `config`, and every run is placed by its cell,
// so `runs` comes out in the unsharded order whatever order the files are given in.
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

namespace uavvlc {

// `names` label the documents in messages (file paths). InputError when a document is
// not a complete bench document, the configs differ, the shard specs do not cover
// 1..N exactly once, or a cell is missing or repeated; also when the shards were made by
// different builds (provenance: commit, dirty flag, build, libraries) unless
// `allow_mixed_builds`. The merged `provenance` keeps every shard's own in `shards`.
nlohmann::json merge_documents(const std::vector<nlohmann::json>& docs, const std::vector<std::string>& names,
                               bool allow_mixed_builds = false);

}  // namespace uavvlc
