#pragma once
// Command lines as a POSIX shell reads them: for the commands mjnav records (command.txt,
// run_info.json) and the scripts it writes (mjnav study --slurm).

#include <string>
#include <vector>

namespace mjnav {

/// `word` as one shell word: unchanged when it holds only characters the shell leaves alone
/// (letters, digits and @%+=:,./_-), else in single quotes ('it'\''s'); a newline is kept
/// inside the quotes, where the shell reads it as part of the word. A NUL fails: no word holds one.
std::string ShellQuote(const std::string& word);

/// The words quoted and joined by spaces.
std::string ShellCommand(const std::vector<std::string>& words);

/// `text` split at white space (no quoting): "--partition=cpu --time 1:00:00" -> 3 words.
std::vector<std::string> SplitWords(const std::string& text);

}  // namespace mjnav
