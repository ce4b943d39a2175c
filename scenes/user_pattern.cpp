#include "scenes/user_pattern.h"

#include <re2/re2.h>

#include "core/error.h"
#include "core/text_sinks.h"

namespace mjnav::scenes {

UserPattern::UserPattern(const std::string& pattern, const std::string& what) : text_(pattern) {
  MJNAV_CHECK(pattern.size() <= kMaxPatternBytes,
              what << ": a pattern of " << pattern.size() << " bytes, more than the " << kMaxPatternBytes << " allowed");
  RE2::Options options;
  options.set_case_sensitive(false);
  options.set_log_errors(false);  // the error is ours to report, in one line
  options.set_max_mem(8 << 20);   // RE2's default, said here: a pattern needing more fails to compile
  auto re = std::make_shared<const RE2>(pattern, options);
  MJNAV_CHECK(re->ok(), what << ": not a regular expression (RE2 syntax): " << PrintableText(re->error()));
  re_ = std::move(re);
}

bool UserPattern::Search(const std::string& text) const { return re_ && RE2::PartialMatch(text, *re_); }

}  // namespace mjnav::scenes
