// The code cache as LLVM's ObjectCache (jit_object_cache.h).
#include "runtime/eval/jit_object_cache.h"

#include <llvm/Bitcode/BitcodeWriter.h>
#include <llvm/Config/llvm-config.h>
#include <llvm/Support/SHA1.h>
#include <llvm/Support/raw_ostream.h>

namespace intgrl::runtime {
namespace {

// Raise it whenever the JIT's set-up changes what the same IR compiles to
// (target options, code generation level, the calls' conventions): the
// objects stored before are then never found.
constexpr const char* kCacheFormat = "intgrl-jit-1";

std::string Hex(llvm::StringRef bytes) {
  static constexpr char kDigits[] = "0123456789abcdef";
  std::string out;
  for (unsigned char b : bytes) {
    out += kDigits[b >> 4];
    out += kDigits[b & 15];
  }
  return out;
}

}  // namespace

std::string CacheKey(const llvm::Module& module, const llvm::orc::JITTargetMachineBuilder& machine,
                     const std::string& kind, const std::string& pipeline) {
  std::string text;
  llvm::raw_string_ostream ir(text);
  ir << kCacheFormat << '\n'
     << LLVM_VERSION_STRING << '\n'
     << machine.getTargetTriple().str() << '\n'
     << machine.getCPU() << '\n'
     << machine.getFeatures().getString() << '\n'
     << kind << '\n'
     << pipeline << '\n';
  // The module as bitcode, which holds all of it as the text form does but
  // is written in about a tenth of the time (the text printer was a tenth
  // of a compiling run's instructions for Appendix B).
  llvm::WriteBitcodeToFile(module, ir);
  ir.flush();
  llvm::SHA1 hash;
  hash.update(text);
  return kind + "-" + Hex(hash.final());
}

bool JitObjectCache::Find(const std::string& key) {
  if (!disk_) return false;
  std::optional<std::string> bytes = disk_->Load(key);
  if (!bytes) return false;
  std::lock_guard lock(mutex_);
  found_[key] = std::move(*bytes);
  return true;
}

bool JitObjectCache::Holds(const std::string& key) {
  std::lock_guard lock(mutex_);
  return found_.count(key) != 0;
}

void JitObjectCache::Remove(const std::string& key) {
  {
    std::lock_guard lock(mutex_);
    found_.erase(key);
  }
  if (disk_) disk_->Remove(key);
}

std::unique_ptr<llvm::MemoryBuffer> JitObjectCache::getObject(const llvm::Module* module) {
  std::lock_guard lock(mutex_);
  auto entry = found_.find(module->getModuleIdentifier());
  if (entry == found_.end()) return nullptr;
  auto object = llvm::MemoryBuffer::getMemBufferCopy(entry->second, module->getModuleIdentifier());
  found_.erase(entry);
  return object;
}

void JitObjectCache::notifyObjectCompiled(const llvm::Module* module, llvm::MemoryBufferRef object) {
  if (disk_) disk_->Store(module->getModuleIdentifier(), object.getBuffer());
}

}  // namespace intgrl::runtime
