#pragma once
// Compact RINEX (Hatanaka 1996, 2008; CRX 1.0 for RINEX 2, CRX 3.0 for RINEX 3) expanded
// in-process: a LineSource that reads a CRX stream and yields the plain RINEX lines it
// stands for, one epoch at a time.
//
// The algorithm, as the format defines it:
//  - the epoch line is a character difference against the previous epoch line (a blank
//    keeps the old character, '&' blanks it, any other character replaces it); a line
//    starting with '&' (CRX 1.0) or '>' (CRX 3.0) is written in full and restarts it;
//  - the receiver clock offset and every observation are integers (the RINEX value with
//    its decimal point removed) coded as differences of order m: "m&v" starts an arc
//    with value v and order m, then each epoch gives the next m-th order difference
//    (orders grow 1, 2, .. m over the first epochs); an empty field ends the arc;
//  - the LLI/SSI flags of a satellite are a character difference against its previous
//    epoch's flags, as for the epoch line (CRX 1.0 blanks the flags of a blank field);
//  - event epochs (flags 2-5) are written in full, their special records unchanged; CRX 3.0
//    lines starting with '&' between epochs are escape lines and are skipped.
// The clock integer has 9 decimals (RINEX 2, F12.9) or 12 (RINEX 3, F15.12).
// Error line numbers are those of the compressed file.

#include <memory>
#include <string>

#include "ommgps/gnss/line_source.hpp"

namespace ommgps::gnss {

// True if a file's first line is the "CRINEX VERS   / TYPE" record.
bool isCompactRinexFirstLine(const std::string& line);

// Wraps a source positioned at the start of a CRX file (its first line not yet read).
// Throws InputError if the CRINEX header is malformed or of an unknown version.
std::unique_ptr<LineSource> expandCompactRinex(std::unique_ptr<LineSource> compact);

}  // namespace ommgps::gnss
