// --merge-reports: the JSON reports of several runs (shards) as one, written to `report` (.json or
// .xml; "" prints JSON on stdout), with the summary line; exit code as a batch of all their entries.
//
// Streamed: each report is read and checked whole (strictly: line and column for what is not JSON,
// the entry's place for what is not a report), keeping of each entry only where its text lies, its
// place in the batch and its status; the entries are then written in the whole batch's order, each
// read again from its text. The peak is the reports' own text and 40 bytes an entry, never a tree of
// them (a 264 MB report of 2M entries took 2.5 GB as one).
#pragma once

#include <string>
#include <vector>

namespace sp {

int mergeReports(const std::vector<std::string>& inputs, const std::string& report);

}  // namespace sp
