#include "ommgps/gnss/hatanaka_line_source.hpp"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <map>
#include <vector>

#include "ommgps/core/input_error.hpp"
#include "rinex_text.hpp"

namespace ommgps::gnss {
namespace {

using rinex::column;

constexpr int kMaxOrder = 9;              // the order is one digit
constexpr int kObsDecimals = 3;           // F14.3
constexpr int kRinex2ClockDecimals = 9;   // F12.9
constexpr int kRinex3ClockDecimals = 12;  // F15.12

// Text difference as the format defines it: a blank keeps the old character, '&' blanks
// it, anything else replaces it; a longer difference extends the text.
void applyTextDifference(std::string& text, std::string_view diff) {
  if (diff.size() > text.size()) text.resize(diff.size(), ' ');
  for (size_t i = 0; i < diff.size(); ++i) {
    if (diff[i] == ' ') continue;
    text[i] = diff[i] == '&' ? ' ' : diff[i];
  }
}

// One arc of differences of one quantity: d[0] is the value, d[k] its k-th difference.
struct DifferenceArc {
  int order = -1;  // -1: no arc (the quantity is absent)
  int steps = 0;   // differences applied since the arc began
  int64_t d[kMaxOrder + 1] = {};

  void start(int arc_order, int64_t value) {
    order = arc_order;
    steps = 0;
    d[0] = value;
  }
  // False where a value would leave 64 bits (no real observation comes near).
  bool advance(int64_t difference) {
    const int m = steps < order ? steps + 1 : order;
    d[m] = difference;
    for (int j = m - 1; j >= 0; --j) {
      if (__builtin_add_overflow(d[j], d[j + 1], &d[j])) return false;
    }
    ++steps;
    return true;
  }
};

struct SatelliteState {
  std::vector<DifferenceArc> arcs;
  std::string flags;  // LLI, SSI per observation, as last decoded
};

// Fixed-point integer as text with `decimals` digits after the point, right-aligned.
std::string formatFixed(int64_t value, int decimals, size_t width) {
  int64_t scale = 1;
  for (int i = 0; i < decimals; ++i) scale *= 10;
  const uint64_t magnitude = value < 0 ? -static_cast<uint64_t>(value) : value;
  std::string frac = std::to_string(magnitude % scale);
  frac.insert(0, decimals - frac.size(), '0');
  std::string text = (value < 0 ? "-" : "") + std::to_string(magnitude / scale) + "." + frac;
  if (text.size() < width) text.insert(0, width - text.size(), ' ');
  return text;
}

class CompactRinexLineSource final : public LineSource {
 public:
  explicit CompactRinexLineSource(std::unique_ptr<LineSource> in) : in_(std::move(in)) {
    readCrinexHeader();
  }

  const std::string& name() const override { return in_->name(); }
  long lineNumber() const override { return in_->lineNumber(); }
  double fractionRead() const override { return in_->fractionRead(); }

 protected:
  bool readLine(std::string& line) override {
    if (out_.empty()) {
      if (in_header_) return passHeaderLine(line);
      if (!expandEpoch()) return false;
    }
    line = std::move(out_.front());
    out_.pop_front();
    return true;
  }

 private:
  [[noreturn]] void fail(const std::string& problem) const {
    throw InputError(name(), lineNumber(), problem);
  }
  void require(std::string& line, const char* what) {
    if (!in_->next(line))
      throw InputError(name(), lineNumber() + 1,
                       std::string("file ends early: expected ") + what + " (Compact RINEX)");
  }

  void readCrinexHeader();
  bool passHeaderLine(std::string& line);
  void noteTypeCount(const std::string& line, std::string_view label);
  bool expandEpoch();
  void readEventRecords(int count);
  void readClock();
  void readSatellite(const std::string& id, SatelliteState& state);
  int typeCount(const std::string& id) const;
  void decodeField(std::string_view token, DifferenceArc& arc);
  void writeEpochLines(const std::vector<std::string>& sats);
  void writeObservations(const std::string& id, const SatelliteState& state);

  std::unique_ptr<LineSource> in_;
  double crx_version_ = 0.0;
  bool rinex3_ = false;
  bool in_header_ = true;
  int rinex2_types_ = 0;
  std::map<char, int> rinex3_types_;
  std::string epoch_line_;  // the decoded epoch line, in its compact layout
  DifferenceArc clock_;
  bool clock_present_ = false;
  std::map<std::string, SatelliteState> previous_;
  std::deque<std::string> out_;
};

void CompactRinexLineSource::readCrinexHeader() {
  std::string line;
  require(line, "the CRINEX VERS   / TYPE record");
  if (!isCompactRinexFirstLine(line) || !rinex::parseReal(column(line, 0, 9), crx_version_))
    fail("expected the CRINEX VERS   / TYPE record with a version in columns 1-9");
  if (crx_version_ != 1.0 && crx_version_ != 3.0)
    fail("unsupported Compact RINEX version " + std::string(rinex::trim(column(line, 0, 9))) +
         ": expected 1.0 or 3.0");
  require(line, "the CRINEX PROG / DATE record");
  if (rinex::headerLabel(line) != "CRINEX PROG / DATE")
    fail("expected the CRINEX PROG / DATE record");
}

// The RINEX header passes through unchanged; the filter only notes the type counts.
bool CompactRinexLineSource::passHeaderLine(std::string& line) {
  if (!in_->next(line)) return false;
  const std::string_view label = rinex::headerLabel(line);
  if (label == "RINEX VERSION / TYPE") {
    double version = 0.0;
    rinex::parseReal(column(line, 0, 9), version);
    rinex3_ = version >= 3.0;
  } else if (label == "END OF HEADER") {
    in_header_ = false;
  } else {
    noteTypeCount(line, label);
  }
  return true;
}

// Header records may also follow event flags 3/4 and change the number of types.
void CompactRinexLineSource::noteTypeCount(const std::string& line, std::string_view label) {
  int count = 0;
  if (label == "# / TYPES OF OBSERV" && rinex::parseInt(column(line, 0, 6), count))
    rinex2_types_ = count;
  else if (label == "SYS / # / OBS TYPES" && line[0] != ' ' &&
           rinex::parseInt(column(line, 3, 3), count))
    rinex3_types_[line[0]] = count;
}

bool CompactRinexLineSource::expandEpoch() {
  constexpr char kDosEndOfFile = '\x1a';
  std::string line;
  do {  // CRX 3.0 lines starting with '&' here are escape (comment) lines
    if (!in_->next(line) || line[0] == kDosEndOfFile) return false;
  } while (rinex::isBlank(line) || (rinex3_ && line[0] == '&'));
  const char restart = rinex3_ ? '>' : '&';
  if (line[0] == restart) {
    epoch_line_ = line;
    if (!rinex3_) epoch_line_[0] = ' ';
    previous_.clear();  // a restarted epoch line restarts every arc and flag string
  } else if (epoch_line_.empty()) {
    fail(std::string("expected an epoch line starting with '") + restart +
         "' (Compact RINEX restart)");
  } else {
    applyTextDifference(epoch_line_, line);
  }
  const size_t flag_at = rinex3_ ? 31 : 28, sats_at = rinex3_ ? 41 : 32;
  int flag = 0, count = 0;
  if (!rinex::parseInt(column(epoch_line_, flag_at, 1), flag) ||
      !rinex::parseInt(column(epoch_line_, flag_at + 1, 3), count) || count < 0)
    fail("expected an epoch line with flag and satellite count (Compact RINEX)");
  if (flag >= 2 && flag <= 5) {
    readEventRecords(count);
    return true;
  }
  std::vector<std::string> sats;
  for (int i = 0; i < count; ++i) {
    const std::string_view id = column(epoch_line_, sats_at + 3 * i, 3);
    if (id.size() != 3) fail("expected " + std::to_string(count) + " satellites in the epoch line");
    sats.emplace_back(id);
  }
  readClock();
  writeEpochLines(sats);
  std::map<std::string, SatelliteState> current;
  for (const std::string& id : sats) {
    auto found = previous_.find(id);
    SatelliteState& state = current[id];
    if (found != previous_.end()) state = std::move(found->second);
    readSatellite(id, state);
    writeObservations(id, state);
  }
  previous_.swap(current);
  return true;
}

// The special records of event flags 2-5 are not compressed; they pass through.
void CompactRinexLineSource::readEventRecords(int count) {
  out_.push_back(rinex3_ ? epoch_line_.substr(0, 35) : epoch_line_.substr(0, 32));
  for (int i = 0; i < count; ++i) {
    std::string record;
    require(record, "a special record of an event epoch");
    noteTypeCount(record, rinex::headerLabel(record));
    out_.push_back(std::move(record));
  }
}

void CompactRinexLineSource::readClock() {
  std::string line;
  require(line, "the receiver clock offset line");
  clock_present_ = !rinex::isBlank(line);
  if (clock_present_)
    decodeField(rinex::trim(line), clock_);
  else
    clock_ = DifferenceArc{};
}

void CompactRinexLineSource::decodeField(std::string_view token, DifferenceArc& arc) {
  const size_t amp = token.find('&');
  int64_t number = 0;
  if (amp != std::string_view::npos) {
    int order = 0;
    if (!rinex::parseInt(token.substr(0, amp), order) || order < 0 || order > kMaxOrder ||
        !rinex::parseInt64(token.substr(amp + 1), number))
      fail("expected an arc start 'order&value' (Compact RINEX), found '" + std::string(token) +
           "'");
    arc.start(order, number);
  } else {
    if (!rinex::parseInt64(token, number))
      fail("expected an integer difference (Compact RINEX), found '" + std::string(token) + "'");
    if (arc.order < 0)
      fail("difference '" + std::string(token) + "' for a quantity that has no arc started");
    if (!arc.advance(number))
      fail("difference '" + std::string(token) + "' takes the value beyond 64 bits");
  }
}

int CompactRinexLineSource::typeCount(const std::string& id) const {
  if (!rinex3_) return rinex2_types_;
  const auto found = rinex3_types_.find(id[0]);
  if (found == rinex3_types_.end())
    fail("satellite " + id + " of a system without SYS / # / OBS TYPES");
  return found->second;
}

void CompactRinexLineSource::readSatellite(const std::string& id, SatelliteState& state) {
  std::string line;
  require(line, ("the observations of satellite " + id).c_str());
  const size_t types = typeCount(id);
  state.arcs.resize(types);
  size_t pos = 0;
  for (size_t k = 0; k < types; ++k) {
    std::string_view token;
    if (pos < line.size()) {
      const size_t space = line.find(' ', pos);
      const size_t end = space == std::string::npos ? line.size() : space;
      token = std::string_view(line).substr(pos, end - pos);
      pos = end + 1;
    }
    if (token.empty())
      state.arcs[k] = DifferenceArc{};  // absent: the arc ends
    else
      decodeField(token, state.arcs[k]);
  }
  if (pos < line.size()) applyTextDifference(state.flags, std::string_view(line).substr(pos));
  // CRX 1.0 defines the flags of a blank field as blank; CRX 3.0 keeps them apart.
  if (rinex3_) return;
  state.flags.resize(std::max(state.flags.size(), 2 * types), ' ');
  for (size_t k = 0; k < types; ++k)
    if (state.arcs[k].order < 0) state.flags[2 * k] = state.flags[2 * k + 1] = ' ';
}

void CompactRinexLineSource::writeEpochLines(const std::vector<std::string>& sats) {
  if (rinex3_) {
    std::string head = epoch_line_.substr(0, 41);
    head.resize(41, ' ');
    if (clock_present_) head += formatFixed(clock_.d[0], kRinex3ClockDecimals, 15);
    out_.push_back(std::move(head));
    return;
  }
  constexpr size_t kSatsPerLine = 12;
  for (size_t i = 0; i == 0 || i < sats.size(); i += kSatsPerLine) {
    std::string text = i == 0 ? epoch_line_.substr(0, 32) : std::string(32, ' ');
    text.resize(32, ' ');
    for (size_t k = i; k < sats.size() && k < i + kSatsPerLine; ++k) text += sats[k];
    if (i == 0 && clock_present_) {
      text.resize(68, ' ');
      text += formatFixed(clock_.d[0], kRinex2ClockDecimals, 12);
    }
    out_.push_back(std::move(text));
  }
}

void CompactRinexLineSource::writeObservations(const std::string& id, const SatelliteState& state) {
  constexpr size_t kPerLine = 5;
  std::string text = rinex3_ ? id : std::string();
  for (size_t k = 0; k < state.arcs.size(); ++k) {
    if (!rinex3_ && k > 0 && k % kPerLine == 0) {
      out_.push_back(std::move(text));
      text.clear();
    }
    const DifferenceArc& arc = state.arcs[k];
    if (arc.order < 0) {
      text.append(16, ' ');
      continue;
    }
    text += formatFixed(arc.d[0], kObsDecimals, 14);
    text += 2 * k < state.flags.size() ? state.flags[2 * k] : ' ';
    text += 2 * k + 1 < state.flags.size() ? state.flags[2 * k + 1] : ' ';
  }
  const size_t last = text.find_last_not_of(' ');
  text.resize(last == std::string::npos ? 0 : last + 1);
  out_.push_back(std::move(text));
}

}  // namespace

bool isCompactRinexFirstLine(const std::string& line) {
  return rinex::headerLabel(line) == "CRINEX VERS   / TYPE";
}

std::unique_ptr<LineSource> expandCompactRinex(std::unique_ptr<LineSource> compact) {
  return std::make_unique<CompactRinexLineSource>(std::move(compact));
}

}  // namespace ommgps::gnss
