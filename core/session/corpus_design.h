// Corpus designs: the common ways of choosing which performances to analyse together, as batch
// tasks (batch_manifest.h) for `kosei-cli manifest`. Each task gets the inputs of one pair and an
// id made of the two files' names without folder and extension, joined by "--" (characters an id
// may not hold become '_'; a repeated id gets "-2", "-3", ... appended). Tasks keep the order of
// `files` (pairs (0,1), (0,2), ..., (1,2), ...); command "analyse", no args.
#pragma once

#include <string>
#include <vector>

#include "core/base/result.h"
#include "core/session/batch_manifest.h"

namespace kosei {

// Every unordered pair of `files`: n (n - 1) / 2 tasks.
std::vector<BatchTask> all_pairs(const std::vector<std::string>& files);

// Every pair of files within one group, a group being the files whose names (without folder)
// give the same key for the regular expression `pattern` (ECMAScript syntax, searched anywhere
// in the name): the text of its first capture group, or of the whole match when it has none.
// Files it does not match belong to no group. Groups are taken in the order of their first file;
// their ids are prefixed with the key and "__". Errors: a pattern that is not a regular
// expression.
Result<std::vector<BatchTask>> pairs_within_groups(const std::vector<std::string>& files,
                                                   const std::string& pattern);

// `reference` paired with every other file of `files` (reference first): n - 1 tasks when
// `reference` is one of the n files (the same path or the same file), n otherwise.
std::vector<BatchTask> against_reference(const std::string& reference,
                                         const std::vector<std::string>& files);

}  // namespace kosei
