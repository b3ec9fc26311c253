// Internal to runtime/jit*.cpp: the code cache (code_cache.h) as LLVM's
// ObjectCache, which ORC's compiler asks before compiling a module and
// tells what it compiled.
//
// A module's key is its identifier, set by the JIT to CacheKey(...): a
// hash of the module's IR before any pass has run, with everything else
// that decides the object (the LLVM version, the target triple, the host
// CPU and its features, the pipeline the JIT runs, kCacheFormat). The JIT
// looks the key up (Find) before it optimizes, so a hit costs neither the
// IR pipeline nor code generation: the compiler is then handed the object.
//
// Safe to use from several threads: the phases' module and a native step
// are compiled on two at once (jit.cpp), each asking for its own object.
#pragma once

#include <map>
#include <mutex>
#include <optional>
#include <string>

#include <llvm/ExecutionEngine/ObjectCache.h>
#include <llvm/ExecutionEngine/Orc/JITTargetMachineBuilder.h>
#include <llvm/IR/Module.h>
#include <llvm/Support/MemoryBuffer.h>

#include "runtime/eval/code_cache.h"

namespace intgrl::runtime {

// `kind` names the module ("phases", "step-RK5"); `pipeline` what the JIT
// does to it before code generation (kOptimizingPipeline, "none").
std::string CacheKey(const llvm::Module& module, const llvm::orc::JITTargetMachineBuilder& machine,
                     const std::string& kind, const std::string& pipeline);

class JitObjectCache final : public llvm::ObjectCache {
 public:
  explicit JitObjectCache(std::optional<CodeCache> disk) : disk_(std::move(disk)) {}

  bool enabled() const { return disk_.has_value(); }
  std::string directory() const { return disk_ ? disk_->directory().string() : std::string(); }

  // Reads the entry of `key`: true if there is a whole one, which getObject
  // then gives (once) for the module with that identifier.
  bool Find(const std::string& key);
  // Whether Find found `key` and getObject has not given it yet: the module
  // need not be optimized, its object is here.
  bool Holds(const std::string& key);
  // Forgets `key`'s entry: LLVM could not link it.
  void Remove(const std::string& key);

  std::unique_ptr<llvm::MemoryBuffer> getObject(const llvm::Module* module) override;
  void notifyObjectCompiled(const llvm::Module* module, llvm::MemoryBufferRef object) override;

 private:
  std::optional<CodeCache> disk_;
  std::mutex mutex_;                         // found_
  std::map<std::string, std::string> found_;  // key -> object, until getObject takes it
};

}  // namespace intgrl::runtime
