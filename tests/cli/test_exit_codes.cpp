// Every kind of library error becomes the exit code README "Exit codes"
// documents, and only src/cli/exit_codes.hpp decides which.
#include <gtest/gtest.h>

#include <set>

#include "exit_codes.hpp"

namespace demold {
namespace {

TEST(ExitCodes, EachErrorKindHasItsDocumentedCode) {
  EXPECT_EQ(exit_code_of(ErrorKind::kInternal), ExitCode::kInternal);
  EXPECT_EQ(static_cast<int>(exit_code_of(ErrorKind::kBadParameter)), 2);
  EXPECT_EQ(static_cast<int>(exit_code_of(ErrorKind::kUnreadableFile)), 3);
  EXPECT_EQ(static_cast<int>(exit_code_of(ErrorKind::kNoSolid)), 4);
  EXPECT_EQ(static_cast<int>(exit_code_of(ErrorKind::kInvalidShape)), 5);
  EXPECT_EQ(static_cast<int>(exit_code_of(ErrorKind::kInvalidDirection)), 6);
  EXPECT_EQ(static_cast<int>(exit_code_of(ErrorKind::kTimeout)), 7);
  EXPECT_EQ(static_cast<int>(exit_code_of(ErrorKind::kOutOfMemory)), 8);
  EXPECT_EQ(static_cast<int>(exit_code_of(ErrorKind::kWriteFailed)), 10);
}

TEST(ExitCodes, AKindAndItsCodeShareTheirName) {
  // Rows of rejected solids name the kind; the CLI's message names the code.
  for (ErrorKind kind :
       {ErrorKind::kInternal, ErrorKind::kUnreadableFile, ErrorKind::kNoSolid,
        ErrorKind::kInvalidShape, ErrorKind::kInvalidDirection,
        ErrorKind::kTimeout, ErrorKind::kOutOfMemory, ErrorKind::kWriteFailed})
    EXPECT_STREQ(error_kind_name(kind), exit_code_name(exit_code_of(kind)));
  EXPECT_STREQ(exit_code_name(exit_code_of(ErrorKind::kBadParameter)),
               "bad_option");
}

}  // namespace
}  // namespace demold
