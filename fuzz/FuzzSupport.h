#pragma once
// Shared by the libFuzzer harnesses: a per-process scratch directory for the readers that
// only take a path (EDFlib opens files by name), removed when the process exits.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <unistd.h>

namespace sare::fuzz {

class ScratchFile {
public:
    // A file name inside a fresh directory under $TMPDIR (or /tmp), unique to this process.
    explicit ScratchFile(const char *fileName)
    {
        const char *tmp = std::getenv("TMPDIR");
        std::string dir = std::string(tmp && *tmp ? tmp : "/tmp") + "/sare-fuzz-XXXXXX";
        if (!mkdtemp(dir.data())) {
            std::perror("mkdtemp");
            std::abort();
        }
        m_dir = dir;
        m_path = m_dir + "/" + fileName;
    }
    ~ScratchFile()
    {
        std::remove(m_path.c_str());
        rmdir(m_dir.c_str());
    }
    ScratchFile(const ScratchFile &) = delete;
    ScratchFile &operator=(const ScratchFile &) = delete;

    // Replaces the file's content with the fuzz input; aborts if the disk refuses (not a find).
    const std::string &write(const std::uint8_t *data, std::size_t size) const
    {
        std::FILE *f = std::fopen(m_path.c_str(), "wb");
        if (!f || (size && std::fwrite(data, 1, size, f) != size) || std::fclose(f) != 0) {
            std::perror(m_path.c_str());
            std::abort();
        }
        return m_path;
    }
    const std::string &path() const { return m_path; }

private:
    std::string m_dir;
    std::string m_path;
};

} // namespace sare::fuzz
