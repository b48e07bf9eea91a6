#pragma once

#include <string>

namespace nbv
{
/// Writes `content` to `path` whole or not at all, so that no reader, and no run killed in the middle, ever finds a
/// cut file: the bytes go to a temporary file beside `path`, are flushed to the disk (fsync), and the temporary
/// file then replaces `path` in one rename(2). Where `path` names no regular file but a device or pipe
/// (`/dev/stdout`, `/dev/full`), it is written in place, every write checked. A symbolic link is followed.
/// Throws std::runtime_error naming `path` and the reason (a full disk, a missing folder, no permission); a file
/// already at `path` is then left as it was, and no temporary file is left behind.
void writeFileAtomically(const std::string &path, const std::string &content);

}  // namespace nbv
