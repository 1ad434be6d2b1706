#pragma once

#include <string>

#include "llama_description/status.h"

namespace llama_description {

/// Writes @p content to @p path so that a failure loses nothing: the bytes go to a temporary file
/// beside @p path, which replaces @p path only once it is complete and synced, and only when @p path
/// is a regular file or does not exist (a directory or a device is refused, not replaced). Errors
/// (a full disk, a directory that cannot be written) are one line naming @p path; the temporary
/// file is removed then and an existing @p path is unchanged.
Status writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace llama_description
