// The files of a dataset folder beyond reading one entry: which files an entry owns, what an
// interrupted write left behind, and removing entries whole. A sample's write commits at one
// point, its JSON (sample_io.h: an entry being rewritten loses its JSON first and gets it back
// last), so a writer killed part-way leaves the old entry or no entry, never new pixels and
// maps under old ground truth; what it leaves is found here.
#pragma once

#include <set>
#include <string>
#include <vector>

namespace shr {

// The sample-format entries of `dir` (list_dataset's .json entries); empty when it holds none,
// is missing, or is a folder of 300-W files.
std::vector<std::string> sample_entries(const std::string& dir);

// The files an entry's JSON names inside its folder (image, maps), and the JSON itself; only
// the JSON when it does not parse.
std::vector<std::string> entry_files(const std::string& json_path);

// Files a killed writer left in a sample-format dataset folder: temporaries (NAME.tmp-PID-R)
// and an entry's image or maps (ID.png, ID.jpg, ID.fp.npy, ID.nfp.npy) with no ID.json, which no
// entry names (the maps even when no entry is left). Empty for a folder of 300-W files.
std::vector<std::string> torn_write_leftovers(const std::string& dir);

// Removes every sample entry of `dir` (list_dataset) whose JSON is not in `kept`, the JSON
// first; returns how many it removed. Never touches a file no removed entry names.
int remove_entries_except(const std::string& dir, const std::set<std::string>& kept);

// Whether an output folder `dir` is missing or empty (but for files being written,
// NAME.tmp-PID-R, and runs' lock files, output_lock.h), so that a command may write into it
// freely; throws "FLAG DIR: is a file, not a folder" when it is a file.
bool is_fresh_output_folder(const std::string& flag, const std::string& dir);

// A command that writes samples (occlude, maps, reconstruct) writes into a missing or empty
// folder or a dataset in the sample format, never over a folder of a user's other files (a
// 000000.png of theirs): throws "FLAG DIR: holds files that are not a dataset ..." otherwise.
// A folder of files being written and lock files alone counts as empty.
void check_dataset_output_folder(const std::string& flag, const std::string& dir);

// Writing sample `id` into `dir` (check_dataset_output_folder's folders, `flag` naming it)
// replaces only that entry's own files: its JSON and the files it names. Throws
// "DIR/ID.png: is no file of sample ID's entry; ..." for any other file in its way (a user's
// photo named 000003.png, or what an interrupted write left: `shr dataset validate` names it).
void check_sample_destination(const std::string& flag, const std::string& dir,
                              const std::string& id);

}  // namespace shr
