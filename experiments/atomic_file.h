#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace oabench {

// Writes a whole file or nothing: the content goes to a temporary file beside `path`, which is
// renamed over `path` only once complete, so a crash or an error never leaves half a file.
// Throws InputError when the folder cannot be written.
void WriteFileAtomically(const std::string& path,
                         const std::function<void(std::ostream&)>& write_content);

// Copies `from` to `to` the same way (a temporary beside `to`, renamed once complete). Throws
// InputError naming both paths when reading or writing fails.
void CopyFileAtomically(const std::string& from, const std::string& to);

// True for the temporaries WriteFileAtomically makes ("NAME.tmp.PID.N").
bool IsTemporaryFileName(const std::string& file_name);

// Removes the temporaries in `folder` (not recursive) left by processes that no longer run (a
// killed run): a live process's temporary is kept. Returns how many were removed.
int RemoveStaleTemporaries(const std::string& folder);

// Throws InputError (naming `what` and the path) unless `path`'s folder exists and is writable
// (and `path` is not a folder). `thing` is what the path should name, for the message.
void CheckWritableFilePath(const std::string& path, const std::string& what,
                           const std::string& thing = "a file");

// Makes the results folder `dir` (and its parents) unless it exists; throws InputError naming
// `what` (the flag) and the cause when it is a file, cannot be made, or is not writable.
void CreateResultsFolder(const std::string& dir, const std::string& what);

// Nothing a user ran is lost: when `dir` holds a result set (an episodes.csv), moves the folder
// aside whole to DIR.previous-N (the first N not taken) and says so on stderr, "COMMAND: earlier
// results in DIR moved to ...". Throws InputError when the move fails, naming `what` (the flag)
// and ending with `advice` (what the user can do instead).
void MoveEarlierResultsAside(const std::string& dir, const std::string& command,
                             const std::string& what, const std::string& advice);

}  // namespace oabench
