#include "seadyn/deck/word_names.h"

#include <array>
#include <vector>

namespace seadyn::deck {

namespace {

struct RecordNames {
  std::string_view keyword;
  std::vector<std::string_view> names;  ///< word 1, 2, ...
};

// From the record tables of sections 6.2-6.18 and 7.1-7.4 (Fortran names as printed).
const std::vector<RecordNames>& Tables() {
  static const std::vector<RecordNames> kTables = {
      {"REST",
       {"TYPE", "NTAPE", "NFILE", "IRST", "IDCHK", "NIPR", "IBG", "DTT", "TMAX", "GAMNEW", "BETNEW",
        "ALPNEW", "DTOUT", "DTRSRT", "CHKWRD"}},
      {"PROB", {"NN", "NE", "IDIR", "JDYN", "IPRO", "INDRAG", "GRAV", "NSFILE"}},
      {"BLOC", {"LBODN", "LBEG", "LEND", "LINC", "LIMSET"}},
      {"BODY", {"I", "IDRB", "ADM", "DBU", "BLEN", "BAMC", "BWND", "BSCD", "BMOM", "MEDMB"}},
      {"ELEM",
       {"I", "IT(1)", "IT(2)", "(unused)", "MAT", "KOMP", "KSKP", "ISIGO", "SIG", "DSO", "MEDIUM"}},
      {"FLOW", {"I", "IFLCOD"}},
      {"FLUI", {"FDEPTH", "CODE", "FVISC", "FGAM"}},
      {"INVE", {"FRCVY", "FLNVY", "FDIVY", "INVENT"}},
      {"LIMI", {"LIMIT", "CORDLM", "TOLIM", "RELFAC", "JANCR", "KBOT", "CBOT", "FRIC", "VFRIC"}},
      {"LINE", {"NUMN", "NOLD", "I", "KSKP", "NBC", "NFIRST", "NCAT", "GCATW", "GCATH", "LIMCAT"}},
      {"LLOC", {"LIMSET", "LBEG", "LEND", "LINC"}},
      {"MATE",
       {"I", "IDRG", "DIAM", "G3", "MED", "CAMC", "TENULT", "IE", "TT(1)", "STR(1)", "TTD", "TTK"}},
      {"NODE", {"I", "KSKP", "X", "Y", "Z", "NODFIX(X)", "NODFIX(Y)", "NODFIX(Z)", "DFLAG"}},
      {"SHIP", {"ISHIP", "LSHP",  "CPROP",    "CR",       "CS",       "CMS",      "SLT",   "SAE",
                "SAS",   "SLWL",  "SBEAM",    "SDRFT",    "SDSP",     "APROP",    "FSFRW", "FSFRC",
                "FSLEN", "FSVEL", "SHIPK(1)", "SHIPK(2)", "SHIPK(3)", "SHIPK(4)", "WDEPTH"}},
      {"STRU", {"ISTRNG"}},
      {"TENS", {"LBEG", "LEND", "LINC", "LCODE", "SIG"}},
      {"TFUN", {"I", "ITFCOD"}},
      // Our user-model data sets (user_records.h).
      {"DRAG", {"NUM", "CN", "CT"}},
      {"TFNU", {"N", "F"}},
      {"CURU", {"N", "VX", "VY", "VZ"}},
      // Section 7.1.
      {"CURR", {"OPTION", "NFLUID", "CURMUL", "NFLVRY"}},
      {"FIX", {"OPTION", "ICODE"}},
      {"FREE", {"OPTION"}},
      {"IMPA", {"OPTION", "IMPNOB", "IMPBOB", "VIB(1)", "VIB(2)", "VIB(3)", "IOPT"}},
      {"INIT", {"OPTION", "VI(1)", "VI(2)", "VI(3)", "NBEG", "NEND", "NINC"}},
      {"KEEP", {"OPTION"}},
      {"LOAD", {"OPTION", "LSET", "FP(1)", "FP(2)", "FP(3)", "NBEG", "NEND", "NINC"}},
      {"LVAR", {"OPTION", "ILF(1)", "ILF(2)", "ILF(3)", "JDLI"}},
      {"MOVE",
       {"OPTION", "INOD", "MC(1)", "MVC(1)", "AMP(1)", "MC(2)", "MVC(2)", "AMP(2)", "MC(3)",
        "MVC(3)", "AMP(3)"}},
      {"OUTP", {"OPTION", "NIPR", "DTOUT", "IBG", "IFXOUT"}},
      {"PAYO", {"OPTION", "JOP", "JPELT", "PAYV", "AMAXL", "NGROW", "NSHRINK", "NELPOI", "NPOVRY"}},
      {"SAVE", {"OPTION", "IRST", "DTRSRT", "NIXPRN"}},
      {"SBUO", {"OPTION", "NODSUR", "NMOTN", "IBS", "SBAMP"}},
      {"SOLU",
       {"OPTION", "SOPTN", "DMU", "RERR", "DERR", "DALPHA", "DBETA", "SRCHFC", "PARMT", "CEPS",
        "NUP", "JMPDT", "LMITER", "KONVRT", "NRUP"}},
      {"STEP", {"OPTION", "JSTEPR", "NSTUP", "HEDINC", "HEDEND"}},
      {"SURF", {"OPTION", "CURNT", "CAD", "KODEC(1)", "KODEC(2)"}},
      {"TIME", {"OPTION", "DT", "TMAX", "T", "DTU", "ALPNEW", "BETNEW", "GAMNEW"}},
      {"WIND", {"OPTION", "WIND", "WAD", "KODEW(1)", "KODEW(2)"}},
      // Section 7.2 - 7.4.
      {"MSOL", {"OPTION", "MODEI1", "MODEI2"}},
      {"FSOL", {"OPTION", "IDRITR", "IFRQUP", "ICMCHF", "ICONMS", "IROLIT", "ALPHA", "BETA"}},
      {"SPEC", {"OPTION", "SPECA", "SPECB", "DOMG", "OMGMN", "OMGMX", "AMPMN"}},
      {"EXTE", {"OPTION", "FRCFAC", "FACLEN", "TIMFAC", "NFILEF"}},
      {"RESU", {"OPTION", "IUNRES", "IBGF"}},
      {"HEAD", {"OPTION", "GHED"}},
      {"RAND", {"OPTION"}},
      {"REGU", {"OPTION"}},
      {"DONE", {"OPTION"}},
      {"RAND-LINE", {"VTYPE", "NUMC", "NDRT", "SFSTAT", "SF3", "SF10", "SF100"}},
      {"REGU-LINE", {"NODE", "LOCAL", "WRFQ", "WAMP", "IICODE", "NUM"}},
      {"CONF", {"TYPE", "HEADING SET"}},
      {"CHEK-LINE", {"CTYPE", "NELD", "ICODE", "JCODE", "CAPY", "CMPID", "SAFAC"}},
  };
  return kTables;
}

std::string Indexed(std::string_view base, int index) {
  return std::string(base) + "(" + std::to_string(index) + ")";
}

}  // namespace

std::string WordName(std::string_view keyword, int word) {
  if (word < 1) return "WORD " + std::to_string(word);
  for (const RecordNames& t : Tables()) {
    if (t.keyword != keyword) continue;
    if (word <= static_cast<int>(t.names.size())) return std::string(t.names[word - 1]);
    // Repeating tails.
    if (keyword == "MATE") {
      // Words 13, 14 = TT(2), STR(2); 15, 16 = TT(3), STR(3); ... (section 6.13).
      const int pair = (word - 13) / 2 + 2;
      return Indexed((word - 13) % 2 == 0 ? "TT" : "STR", pair);
    }
    if (keyword == "FLOW") return Indexed("FLPAR", word - 2);
    if (keyword == "TFUN") return Indexed("TPARM", word - 2);
    if (keyword == "STRU") return Indexed("KSTRNG", word - 1);
    if (keyword == "FIX") return Indexed("CODE", word - 2);
    if (keyword == "FREE") return Indexed("CODE", word - 1);
    break;
  }
  return "WORD " + std::to_string(word);
}

}  // namespace seadyn::deck
