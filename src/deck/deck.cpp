// The case driver: title card, then START + paired group (+ UPDATE, COMGEN/TRAIN, wheelset cards)
// until NTYPE=5 (Section 3.1).
#include "dynalist/deck/deck.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdint>
#include <cstring>

#include "dynalist/deck/namelist.hpp"
#include "fixed_cards.hpp"

namespace dynalist::deck {

namespace {

bool blank(const Card& c) { return c.text.find_first_not_of(' ') == std::string::npos; }

std::string rtrim(std::string s) {
  const auto e = s.find_last_not_of(' ');
  s.erase(e == std::string::npos ? 0 : e + 1);
  return s;
}

std::string excerpt(const Card& c) {
  std::string s = rtrim(c.text);
  s.erase(0, s.find_first_not_of(' '));
  if (s.size() > 24) s = s.substr(0, 24) + "...";
  return s;
}

const char* paired_group(long ntype) {
  switch (ntype) {
    case 1: return "COMPO";
    case 2: return "EDITT";
    case 3: return "SYN";
    case 4: return "SHAKE";
    default: return "";
  }
}

class DeckParser {
 public:
  DeckParser(Deck& d, Diagnostics& diags, const ReadOptions& opt) : d_(d), diags_(diags), opt_(opt) {}

  void run() {
    if (d_.cards.empty()) throw InputError(SourceLoc{d_.name, 0, 0}, "deck is empty (0 bytes): card 1 must be the title");
    refuse_unreadable_line_ends();
    refuse_blank_deck();
    title(d_.cards.front());
    GroupValues start_acc("START", SourceLoc{});
    while (next_nonblank()) {
      const Card& c = d_.cards[i_];
      const auto ns = namelist_start(c);
      if (!ns || ns->group != "START") not_expected(c, "$START");
      Case k;
      const std::size_t first = i_;
      k.start_given = read_namelist(d_.cards, i_, d_.name, diags_, namelist_options());
      k.loc = k.start_given.loc();
      start_acc.merge_from(k.start_given);
      k.start = start_acc;
      const GroupValues& ntype_from = k.start_given.has("NTYPE") ? k.start_given : start_acc;
      const double ntype = ntype_from.real("NTYPE");
      if (ntype < 1 || ntype > 5)
        throw InputError(ntype_from.loc_of("NTYPE"),
                         "NTYPE must be 1, 2, 3, 4 or 5, found " + std::to_string(static_cast<long>(ntype)));
      k.ntype = static_cast<int>(ntype);
      if (k.ntype == 5) {
        record(k, first);
        d_.cases.push_back(std::move(k));
        d_.ended = true;
        if (next_nonblank())
          diags_.warn(SourceLoc{d_.name, d_.cards[i_].number, 0}, "cards after $START NTYPE=5 ignored");
        return;
      }
      paired(k);
      record(k, first);
      d_.cases.push_back(std::move(k));
    }
    const int last = d_.cards.back().number;
    diags_.warn(SourceLoc{d_.name, last, 0}, "deck ends without $START NTYPE=5,$END");
  }

 private:
  void title(const Card& c) {
    if (c.text[0] != ' ') {
      check_column1(c, d_.name, diags_);
      d_.title = rtrim(c.text);
    } else {
      d_.title = rtrim(c.text.substr(1));
    }
    if (namelist_start(c))
      diags_.warn(SourceLoc{d_.name, c.number, 0}, "card 1 is read as the title, but it looks like a namelist card");
  }

  // Carriage returns without line feeds (classic Mac OS line ends) make the whole deck one card,
  // which would be read as the title of a deck with no cases.
  void refuse_unreadable_line_ends() const {
    if (d_.cards.size() != 1) return;
    const std::string& raw = d_.cards.front().raw;
    const auto cr = raw.find('\r');
    if (cr == std::string::npos) return;
    const auto lines = std::count(raw.begin(), raw.end(), '\r') + 1;
    throw InputError(SourceLoc{d_.name, 1, static_cast<int>(std::min<std::size_t>(cr, 79)) + 1},
                     "the deck's lines end in carriage returns without line feeds (" + std::to_string(lines) +
                         " lines): it would be read as one card; convert the line ends to LF or CR LF");
  }

  // A deck of blank cards only has no title and no case: nothing would be run.
  void refuse_blank_deck() const {
    if (!std::all_of(d_.cards.begin(), d_.cards.end(), blank)) return;
    const std::size_t n = d_.cards.size();
    throw InputError(end_of_deck(d_.cards, d_.name),
                     "deck holds only blank cards (" + std::to_string(n) + (n == 1 ? " card" : " cards") +
                         "): card 1 must be the title, then $START");
  }

  // Skips blank cards (with a warning); false at the end of the deck.
  bool next_nonblank() {
    while (i_ < d_.cards.size() && blank(d_.cards[i_])) {
      diags_.warn(SourceLoc{d_.name, d_.cards[i_].number, 0}, "blank card ignored");
      ++i_;
    }
    return i_ < d_.cards.size();
  }

  [[noreturn]] void not_expected(const Card& c, const std::string& expected) {
    const int col = static_cast<int>(c.text.find_first_not_of(' ')) + 1;
    if (auto ns = namelist_start(c)) {
      if (!is_group(ns->group) && ns->group != "EDIT")
        throw InputError(SourceLoc{d_.name, c.number, col},
                         "unknown namelist group $" + ns->group + " (expected " + expected + ")");
      throw InputError(SourceLoc{d_.name, c.number, col}, "expected " + expected + ", found $" + ns->group);
    }
    throw InputError(SourceLoc{d_.name, c.number, col}, "card " + std::to_string(c.number) +
                                                            " is not the start of a namelist group: '" +
                                                            excerpt(c) + "' (expected " + expected + ")");
  }

  NamelistOptions namelist_options(const GroupValues* sizes = nullptr) const {
    NamelistOptions o;
    o.limits = opt_.limits;
    o.sizes = sizes;
    return o;
  }

  GroupValues expect_group(const std::string& group, const std::string& after) {
    if (!next_nonblank())
      throw InputError(end_of_deck(d_.cards, d_.name), "deck ends after " + after + ": expected $" + group);
    const Card& c = d_.cards[i_];
    const auto ns = namelist_start(c);
    const bool alias = group == "EDITT" && ns && ns->group == "EDIT";
    if (!ns || (ns->group != group && !alias)) not_expected(c, "$" + group + " after " + after);
    return read_namelist(d_.cards, i_, d_.name, diags_, namelist_options(group == "UPDATE" ? &compo_ : nullptr));
  }

  void paired(Case& k) {
    const std::string after = "$START NTYPE=" + std::to_string(k.ntype) + " at card " + std::to_string(k.loc.card);
    k.group = expect_group(paired_group(k.ntype), after);
    detail::CardStream in(d_.cards, i_, d_.name, diags_);
    if (k.ntype == 1) {
      compo_ = *k.group;
      if (k.group->integer("NEWDAT") == 1) {
        k.update = expect_group("UPDATE", "$COMPO NEWDAT=1 at card " + std::to_string(k.group->loc().card));
      }
      const long igen = k.group->integer("IGEN");
      if (igen < 0 || igen > 3)
        throw InputError(k.group->loc_of("IGEN"), "IGEN must be 0, 1, 2 or 3, found " + std::to_string(igen));
      if (igen == 1) k.comgen = detail::read_comgen(in, opt_.limits);
      if (igen == 2 || igen == 3) k.train = detail::read_train(in, igen == 3);
    } else if (k.ntype == 4) {
      const long n = k.group->integer("NWHEEL");
      if (n < 0 || n > opt_.limits.max_dimension)
        throw InputError(k.group->loc_of("NWHEEL"), "NWHEEL must be between 0 and " +
                                                        std::to_string(opt_.limits.max_dimension) + ", found " +
                                                        std::to_string(n));
      k.wheelsets = detail::read_wheelset_forces(in, n);
    }
  }

  void record(Case& k, std::size_t first) const {
    for (std::size_t c = first; c < i_; ++c) k.cards.push_back(d_.cards[c].number);
  }

  Deck& d_;
  Diagnostics& diags_;
  const ReadOptions& opt_;
  std::size_t i_ = 1;  // card 1 is the title
  GroupValues compo_;  // sizes for the UPDATE that may follow
};

}  // namespace

Deck parse_deck(const std::string& text, const std::string& deck_name, Diagnostics& diags,
                const ReadOptions& options) {
  Deck d;
  d.name = deck_name;
  d.cards = split_cards(text, deck_name, diags);
  DeckParser(d, diags, options).run();
  return d;
}

std::string read_deck_text(const std::string& path, const SizeLimits& limits) {
  const bool from_stdin = path == kStandardInput;
  const std::string name = deck_name(path);
  const int fd = from_stdin ? STDIN_FILENO : ::open(path.c_str(), O_RDONLY | O_CLOEXEC);
  if (fd < 0) throw InputError(SourceLoc{name, 0, 0}, std::string("cannot read the deck file: ") + std::strerror(errno));
  // Closes what was opened here (never standard input) on every way out.
  const auto done = [&] {
    if (!from_stdin) ::close(fd);
  };
  struct stat st {};
  if (::fstat(fd, &st) == 0 && S_ISDIR(st.st_mode)) {
    done();
    throw InputError(SourceLoc{name, 0, 0}, std::string("cannot read the deck file: ") + std::strerror(EISDIR));
  }
  const auto max_bytes = static_cast<std::size_t>(limits.max_deck_bytes());
  const auto too_long = [&] {
    done();
    return InputError(SourceLoc{name, 0, 0}, "the deck file is larger than " + std::to_string(max_bytes) +
                                                 " bytes, the size guard (--max-size raises it): is it a card deck?");
  };
  if (S_ISREG(st.st_mode) && static_cast<std::uintmax_t>(st.st_size) > max_bytes) throw too_long();
  // Read to the end: a pipe (process substitution, standard input) delivers the deck in pieces;
  // a device such as /dev/zero never ends, and stops at the guard.
  std::string text;
  char buf[65536];
  for (;;) {
    if (text.size() > max_bytes) throw too_long();
    const ssize_t got = ::read(fd, buf, sizeof buf);
    if (got < 0) {
      if (errno == EINTR) continue;
      const int err = errno;
      done();
      throw InputError(SourceLoc{name, 0, 0}, std::string("error while reading the deck file: ") + std::strerror(err));
    }
    if (got == 0) break;
    text.append(buf, static_cast<std::size_t>(got));
  }
  done();
  return text;
}

std::string deck_name(const std::string& path) { return path == kStandardInput ? std::string(kStandardInputName) : path; }

Deck read_deck(const std::string& path, Diagnostics& diags, const ReadOptions& options) {
  return parse_deck(read_deck_text(path, options.limits), deck_name(path), diags, options);
}

}  // namespace dynalist::deck
