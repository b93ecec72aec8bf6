#include "dynalist/core/error.hpp"

#include <gtest/gtest.h>

namespace dynalist {
namespace {

TEST(Errors, InputErrorNamesDeckCardAndColumn) {
  InputError e({"decks/x.dat", 12, 7}, "unknown variable 'NCOM' in group COMPO");
  EXPECT_EQ(e.formatted(), "decks/x.dat:12:7: error: unknown variable 'NCOM' in group COMPO");
  EXPECT_STREQ(e.what(), "unknown variable 'NCOM' in group COMPO");
}

TEST(Errors, LocationsOmitWhatIsUnknown) {
  EXPECT_EQ(to_string(SourceLoc{"d.dat", 3, 0}), "d.dat:3");
  EXPECT_EQ(to_string(SourceLoc{"d.dat", 0, 0}), "d.dat");
  EXPECT_EQ(to_string(SourceLoc{}), "<input>");
}

TEST(Errors, DataFileAndNumericalErrorsNameTheirSubject) {
  EXPECT_EQ(DataFileError("tapes/TAPE10", "checksum mismatch (file corrupt)").formatted(),
            "tapes/TAPE10: error: checksum mismatch (file corrupt)");
  EXPECT_EQ(NumericalError("component 1.00", "singular mass matrix").formatted(),
            "component 1.00: error: singular mass matrix");
}

TEST(Errors, ControlCharactersFromTheDeckAreShownNotSent) {
  InputError e({"d.dat", 2, 1}, "card 2 is not the start of a namelist group: '\x1b[31mRED\a\r'");
  EXPECT_EQ(e.formatted(), "d.dat:2:1: error: card 2 is not the start of a namelist group: '\\x1b[31mRED\\x07\\x0d'");
  EXPECT_EQ(DataFileError("a\x7f.lst", "cannot write").formatted(), "a\\x7f.lst: error: cannot write");
  EXPECT_EQ(NumericalError("system", "two\nlines\tand a tab, \xe9 as it is").formatted(),
            "system: error: two\nlines\tand a tab, \xe9 as it is");
  Diagnostics d;
  d.warn(SourceLoc{"d.dat", 3, 1}, "text past column 80 ignored: '\x1b]0;title\x07'");
  EXPECT_EQ(format(d.items()[0]), "d.dat:3:1: warning: text past column 80 ignored: '\\x1b]0;title\\x07'");
}

TEST(Errors, DiagnosticsCollectWarningsInOrder) {
  Diagnostics d;
  d.warn(SourceLoc{"d.dat", 2, 1}, "column 1 is not blank");
  d.warn("component 2.00", "badly conditioned eigenvectors");
  d.note(SourceLoc{"d.dat", 9, 0}, "EDIT is read as EDITT");
  ASSERT_EQ(d.items().size(), 3u);
  EXPECT_EQ(d.warning_count(), 2u);
  EXPECT_EQ(format(d.items()[0]), "d.dat:2:1: warning: column 1 is not blank");
  EXPECT_EQ(format(d.items()[1]), "component 2.00: warning: badly conditioned eigenvectors");
  EXPECT_EQ(format(d.items()[2]), "d.dat:9: note: EDIT is read as EDITT");
}

}  // namespace
}  // namespace dynalist
