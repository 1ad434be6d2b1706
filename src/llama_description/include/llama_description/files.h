#pragma once

#include <string>

#include "llama_description/status.h"

namespace llama_description {

/// An error naming @p path when it exists but is not a regular file (a directory, a device, a pipe):
/// the stack's readers would fail or block on one in ways they do not report. Success otherwise; a
/// missing file is left to the caller's own message.
Status refuseNonRegularFile(const std::string& path);

/// Writes @p content to @p path so that a failure loses nothing: the bytes go to a temporary file
/// beside @p path, which replaces @p path only once it is complete and synced, and only when @p path
/// is a regular file or does not exist (a directory or a device is refused, not replaced). Errors
/// (a full disk, a directory that cannot be written) are one line naming @p path; the temporary
/// file is removed then and an existing @p path is unchanged.
Status writeFileAtomically(const std::string& path, const std::string& content);

}  // namespace llama_description
