// Atomic output (SPEC §8): a file is written to a temporary sibling, flushed to disk and renamed
// over its target, so a killed run never leaves a truncated file that looks complete.
#pragma once

#include <string>

namespace smcbench {

/// Writes `content` to `path` atomically. @throws std::runtime_error naming the path on failure.
void write_file_atomically(const std::string& path, const std::string& content);

/// Creates `path` and its parents as directories. @throws std::runtime_error when a component
/// is a file or cannot be created.
void make_directories(const std::string& path);

/// Checks that `path` is (or can be made) a writable directory without creating it.
/// @throws std::runtime_error explaining why not.
void check_output_directory(const std::string& path);

}  // namespace smcbench
