#pragma once
// EDFlib keeps its open files in one process-wide table that edfopen_file_readonly,
// edfopen_file_writeonly and edfclose_file update without a lock (and it refuses a file that is
// open already). A GUI reads recordings on its analysis thread while the session writer records
// and a batch `sare emg summary` reads on several threads, so every open and close in the
// program goes through this one mutex; the reader holds it from open to close.

#include <mutex>

namespace sare::storage {

std::mutex &edflibTable();

} // namespace sare::storage
