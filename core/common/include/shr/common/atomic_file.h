// Writing a file so that readers see either the old contents or the new, never a part: the
// contents go to a temporary file beside it, which is flushed to the disk (fsync) and then
// replaces it by a rename (atomic on one file system), after which the folder is flushed too.
// The temporary file is created exclusively (O_EXCL | O_NOFOLLOW) under a name no one can
// plant beforehand, NAME.tmp-PID-R with R random, and takes the mode (and, for root, the
// owner) of the file it replaces; a file this user could not write in place is refused. A
// symbolic link at the path is replaced, never written through.
// An annotator's correction or a session must not leave half a file behind when the disk
// fills, the writer throws or is killed, or the machine loses power (without the fsync, ext4
// may commit the rename before the data: an empty file after a crash).
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace shr {

// Calls `write` on a stream into a temporary file in `path`'s folder, then renames it onto
// `path`. When `write` throws, the stream fails or the rename fails, the temporary file is
// removed and `path` is left as it was; the error is std::runtime_error "PATH: cannot write"
// (with the reason), or what `write` threw.
void write_file_atomically(const std::string& path, const std::function<void(std::ostream&)>& write);

// The same for writers that take a file name, not a stream (cv::imwrite, torch::save, a
// TorchScript module's save): `write` is given the temporary path to write.
void write_via_temporary_path(const std::string& path,
                              const std::function<void(const std::string& temporary)>& write);

// The same for a folder of files that belong together (a training checkpoint: weights,
// optimiser, state): `write` fills a new folder beside `dir`, which then takes `dir`'s place
// in one atomic exchange of the two names; the previous folder stays whole until then, and is
// removed after. Folders that a killed writer left beside `dir` are removed first.
void write_folder_atomically(const std::string& dir,
                             const std::function<void(const std::string& staging)>& write);

// The same for a description and the data file it names, which must change together (a
// policy's NAME.json and its weights; a detector's NAME.json and its TorchScript module):
// `write_data` writes the data to the temporary path it is given, which then takes a name of
// its own, "STEM.<16 hex digits of a hash of its bytes>EXTENSION" beside `description_path`,
// so that it never replaces the data the current description names; then
// `write_description(name)` writes the description naming it (atomically: the moment the pair
// changes); then the data files the description had before (STEM.<16 hex>EXTENSION and
// STEMEXTENSION) are removed, with the temporary files of this pair's killed writers. Killed
// at any point, the writer leaves the old pair or the new one.
// Returns the data file's name.
std::string write_described_file(const std::string& description_path, const std::string& extension,
                                 const std::function<void(const std::string& temporary)>& write_data,
                                 const std::function<void(const std::string& name)>& write_description);

// Flushes a file or a folder to the disk; throws naming it when that fails.
void sync_to_disk(const std::string& path);

// Whether `name` is one of the temporary files these writers leave when they are killed
// before the rename (NAME.tmp-PID-R): never data, safe to remove once process PID is gone.
bool is_temporary_file_name(const std::string& name);

// Removes the temporary files and staging folders in `folder` whose writing process is gone
// (killed before its rename); returns how many. Another live process's are left alone.
int remove_dead_writers_temporaries(const std::string& folder);

}  // namespace shr
