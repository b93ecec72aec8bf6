#include "dynalist/cli/driver.hpp"

#include <new>
#include <string>

#include "dynalist/cli/memory_estimate.hpp"
#include "dynalist/cli/size_guards.hpp"
#include "dynalist/cli/stage_times.hpp"
#include "dynalist/cli/strict_limits.hpp"

namespace dynalist::cli {

report::PrintFlags print_flags(const deck::GroupValues& start) {
  report::PrintFlags f;
  f.ifout = static_cast<int>(start.integer("IFOUT"));
  f.imatx = static_cast<int>(start.integer("IMATX"));
  f.ialt = static_cast<int>(start.integer("IALT"));
  f.inovec = static_cast<int>(start.integer("INOVEC"));
  return f;
}

void progress_stage(RunContext& ctx, int segment, std::string_view step) {
  std::string text = "Segment " + std::to_string(segment) + ", case " + std::to_string(ctx.case_number);
  if (!step.empty()) text += ": " + std::string(step);
  ctx.progress.stage(text);
}

datafile::Tapes::FolderUse tape_use(const deck::Deck& deck) {
  datafile::Tapes::FolderUse use;
  bool cdf_written = false, mdf_written = false;
  for (const auto& c : deck.cases) {
    const bool reads_cdf = (c.ntype == 1 && c.start.integer("NEWTAP") != 0) || c.ntype == 2 || c.ntype == 3;
    if ((reads_cdf && !cdf_written) || (c.ntype == 4 && !mdf_written)) use.reads_saved = true;
    cdf_written = cdf_written || c.ntype == 1 || c.ntype == 2;
    mdf_written = mdf_written || c.ntype == 1 || c.ntype == 3;
    use.writes = use.writes || cdf_written || mdf_written;
    if (c.ntype == 5) break;  // normal termination: later cases are not run
  }
  return use;
}

void run_cases(RunContext& ctx, const std::function<void()>& after_case) {
  for (const auto& c : ctx.deck.cases) {
    ++ctx.case_number;
    if (c.ntype >= 1 && c.ntype <= 4) progress_stage(ctx, static_cast<int>(c.ntype));
    check_size_limits(c, ctx.options.limits);
    if (ctx.options.strict_limits) check_legacy_limits(c);
    if (c.ntype == 1 && c.group) check_memory(segment1_memory(*c.group), memory_limit(ctx.options.max_memory));
    if (c.ntype < 1 || c.ntype > 4) return;  // NTYPE=5: normal termination
    // Only Segment 4 reads TAPE12: any other case gets the memory of the M.D.F. content kept in memory.
    if (c.ntype != 4) ctx.tapes.forget_mdf();
    try {
      switch (c.ntype) {
        case 1: {
          const StageTimes::Scope t(stage_times(), "Segment 1");
          run_segment1(ctx, c);
          break;
        }
        case 2: run_segment2(ctx, c); break;
        case 3: run_segment3(ctx, c); break;
        default: {
          const StageTimes::Scope t(stage_times(), "Segment 4");
          run_segment4(ctx, c);
          break;
        }
      }
    } catch (const std::bad_alloc&) {
      // The case's memory was freed by the unwinding: the message can be built.
      throw NumericalError("case " + std::to_string(ctx.case_number),
                           "out of memory in Segment " + std::to_string(c.ntype) +
                               " (the model needs more memory than the machine or the process's limits give)");
    }
    if (after_case) after_case();
  }
}

}  // namespace dynalist::cli
