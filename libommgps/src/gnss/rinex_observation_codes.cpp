#include "ommgps/gnss/rinex_observation_codes.hpp"

#include <cctype>

namespace ommgps::gnss {
namespace {

// Band-and-attribute ("1C") of a RINEX 2 band digit for a system, for the types C, L, D
// and S; P1/P2 are handled apart. Empty where the band does not exist for the system.
std::string_view bandAttribute(char band, System sys) {
  switch (sys) {
    case System::Gps:
      return band == '1' ? "1C" : band == '2' ? "2W" : band == '5' ? "5X" : "";
    case System::Glonass:
      return band == '1' ? "1C" : band == '2' ? "2P" : "";
    case System::Galileo:
      return band == '1'   ? "1X"
             : band == '5' ? "5X"
             : band == '6' ? "6X"
             : band == '7' ? "7X"
             : band == '8' ? "8X"
                           : "";
    case System::Beidou:
      return band == '2' ? "2I" : band == '6' ? "6I" : band == '7' ? "7I" : "";
    case System::Qzss:
      return band == '1' ? "1C" : band == '2' ? "2X" : band == '5' ? "5X" : band == '6' ? "6X" : "";
    case System::Sbas:
      return band == '1' ? "1C" : band == '5' ? "5X" : "";
    case System::Navic:
      return "";
  }
  return "";
}

}  // namespace

bool isKnownRinex2Name(std::string_view name) {
  if (name.size() != 2) return false;
  const char type = name[0], band = name[1];
  if (type == 'P') return band == '1' || band == '2';
  const bool type_ok = type == 'C' || type == 'L' || type == 'D' || type == 'S';
  const bool band_ok = band == '1' || band == '2' || (band >= '5' && band <= '8');
  return type_ok && band_ok;
}

std::string rinex3CodeFromRinex2(std::string_view name, System sys) {
  if (!isKnownRinex2Name(name)) return {};
  if (name[0] == 'P') {  // P(Y) code: GPS W tracking, GLONASS P
    if (sys == System::Gps) return name[1] == '1' ? "C1W" : "C2W";
    if (sys == System::Glonass) return name[1] == '1' ? "C1P" : "C2P";
    return {};
  }
  // RINEX 2.11: GPS C2 is the civil L2C code, not the P(Y) band-2 tracking of L2/S2/D2.
  if (name == "C2" && sys == System::Gps) return "C2X";
  if (name == "C2" && sys == System::Glonass) return "C2C";
  const std::string_view rest = bandAttribute(name[1], sys);
  if (rest.empty()) return {};
  std::string code(1, name[0]);
  code += rest;
  return code;
}

std::string currentRinex3Code(std::string code, System sys, double version) {
  const bool rinex302 = version >= 3.015 && version < 3.025;
  const bool b1 =
      code.size() == 3 && code[1] == '1' && (code[2] == 'I' || code[2] == 'Q' || code[2] == 'X');
  if (sys == System::Beidou && rinex302 && b1) code[1] = '2';
  return code;
}

bool isRinex3Code(std::string_view code) {
  if (code.size() != 3) return false;
  const char type = code[0];
  const bool type_ok = type == 'C' || type == 'L' || type == 'D' || type == 'S' || type == 'X';
  return type_ok && code[1] >= '1' && code[1] <= '9' &&
         std::isupper(static_cast<unsigned char>(code[2]));
}

bool systemFromLetter(char letter, System& sys) {
  switch (letter) {
    case ' ':
    case 'G':
      sys = System::Gps;
      return true;
    case 'R':
      sys = System::Glonass;
      return true;
    case 'E':
      sys = System::Galileo;
      return true;
    case 'C':
      sys = System::Beidou;
      return true;
    case 'J':
      sys = System::Qzss;
      return true;
    case 'S':
      sys = System::Sbas;
      return true;
    case 'I':
      sys = System::Navic;
      return true;
    default:
      return false;
  }
}

}  // namespace ommgps::gnss
