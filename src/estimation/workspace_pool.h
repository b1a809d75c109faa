#pragma once
// Reusable per-call workspaces for a const, thread-safe object (the estimator): a call
// leases one, uses it alone, and the lease returns it. The pool grows to the number of
// concurrent callers and no further, so warm calls allocate nothing; it replaces
// thread_local buffers, which belong to no object and outlive it.

#include <memory>
#include <mutex>
#include <utility>
#include <vector>

namespace pe_rrtstar {

template <class Workspace>
class WorkspacePool {
 public:
  /// Exclusive use of one workspace until destruction.
  class Lease {
   public:
    Lease(WorkspacePool& pool, std::unique_ptr<Workspace> workspace)
        : pool_(pool), workspace_(std::move(workspace)) {}
    ~Lease() { pool_.giveBack(std::move(workspace_)); }
    Lease(const Lease&) = delete;
    Lease& operator=(const Lease&) = delete;

    Workspace& operator*() const { return *workspace_; }

   private:
    WorkspacePool& pool_;
    std::unique_ptr<Workspace> workspace_;
  };

  Lease lease() {
    std::unique_ptr<Workspace> workspace;
    {
      const std::lock_guard<std::mutex> lock(mutex_);
      if (!free_.empty()) {
        workspace = std::move(free_.back());
        free_.pop_back();
      }
    }
    if (!workspace) workspace = std::make_unique<Workspace>();
    return Lease(*this, std::move(workspace));
  }

 private:
  void giveBack(std::unique_ptr<Workspace> workspace) {
    const std::lock_guard<std::mutex> lock(mutex_);
    free_.push_back(std::move(workspace));
  }

  std::mutex mutex_;
  std::vector<std::unique_ptr<Workspace>> free_;
};

}  // namespace pe_rrtstar
