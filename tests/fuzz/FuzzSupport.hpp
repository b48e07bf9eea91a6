#pragma once

// What every loader harness shares: libFuzzer hands it bytes, the loaders read files, so the bytes go to a file of
// this process's own (a fixed name per harness, rewritten for each input) and the loader reads that. A loader may
// refuse any input with an exception; everything else (a crash, a sanitizer report, a hang, an allocation beyond
// libFuzzer's -rss_limit_mb) is a finding.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>

namespace nbv_fuzz
{
/// The world-cell cap the octree harnesses pass to the loader instead of nbv::kMaxWorldCells. A few hundred bytes
/// of octree span millions of cells, and under ASan a world costs about a microsecond a cell to build (most of it
/// the distance transform): at the full cap an input took up to 10 s, at this one it takes at most about 1 s, and
/// slices above it still reach the refusal.
constexpr std::size_t kWorldCells = 1'000'000u;

/// A path in the temporary directory, unique to this process, with `file_name` as its last part.
inline std::string scratchPath(const std::string &file_name)
{
    const std::filesystem::path directory =
        std::filesystem::temp_directory_path() / ("nbv_fuzz_" + std::to_string(getpid()));
    std::filesystem::create_directories(directory);
    return (directory / file_name).string();
}

/// Writes `size` bytes to `path`, replacing what was there.
inline void writeBytes(const std::string &path, const std::uint8_t *data, std::size_t size)
{
    std::ofstream(path, std::ios::binary | std::ios::trunc)
        .write(reinterpret_cast<const char *>(data), static_cast<std::streamsize>(size));
}

/// Runs `load`; the exceptions a loader throws for bad input are its answer, not a finding.
template <typename Load>
void refusalIsFine(Load &&load)
{
    try
    {
        load();
    }
    catch (const std::exception &)
    {
    }
}

}  // namespace nbv_fuzz
