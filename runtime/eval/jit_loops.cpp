// Loops for runs of copies over consecutive slots (jit_loops.h).
#include "runtime/eval/jit_loops.h"

namespace intgrl::runtime {
namespace {

// The copies one instruction makes, in its order: Mov one, Mov2 two.
int CopiesOf(const Instr& in, std::uint32_t (&dest)[2], std::uint32_t (&source)[2]) {
  if (in.op == Op::Mov) {
    dest[0] = in.d;
    source[0] = in.a;
    return 1;
  }
  if (in.op == Op::Mov2) {
    dest[0] = in.d;
    source[0] = in.a;
    dest[1] = in.b;
    source[1] = in.aux;
    return 2;
  }
  return 0;
}

}  // namespace

CopyRun FindCopyRun(const std::vector<Instr>& stream, std::size_t i, const std::vector<bool>& starts_block) {
  CopyRun run;
  std::uint32_t dest[2], source[2];
  for (std::size_t j = i; j < stream.size() && (j == i || !starts_block[j]); ++j) {
    const int n = CopiesOf(stream[j], dest, source);
    if (n == 0) break;
    if (run.count == 0) {
      run.dest = dest[0];
      run.source = source[0];
    }
    bool continues = true;
    for (int c = 0; c < n; ++c) {
      continues = continues && dest[c] == run.dest + run.count + static_cast<std::uint32_t>(c) &&
                  source[c] == run.source + run.count + static_cast<std::uint32_t>(c);
    }
    if (!continues) break;
    run.count += static_cast<std::uint32_t>(n);
    run.instructions = j - i + 1;
  }
  if (run.count < kMinCopyRun) return CopyRun{};
  return run;
}

void EmitCopyLoop(llvm::IRBuilder<>& b, llvm::Function* fn, llvm::Value* v, const CopyRun& run) {
  EmitCountedLoop(b, fn, run.count, "copy", "copied", [&](llvm::Value* k) {
    llvm::Value* from = b.CreateInBoundsGEP(b.getDoubleTy(), v, b.CreateAdd(k, b.getInt64(run.source)));
    llvm::Value* to = b.CreateInBoundsGEP(b.getDoubleTy(), v, b.CreateAdd(k, b.getInt64(run.dest)));
    b.CreateStore(b.CreateLoad(b.getDoubleTy(), from), to);
  });
}

}  // namespace intgrl::runtime
