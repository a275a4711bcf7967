#include <sketchform/anim/evaluate.hpp>
#include <sketchform/eval/evaluator.hpp>
#include <sketchform/generate/lathe.hpp>
#include <sketchform/generate/sweep.hpp>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <thread>
#include <unordered_set>
#include <utility>
#include <vector>

namespace sf {

FrameStats Evaluator::evaluate(const Document& doc, float frame, unsigned threads) {
    const auto start = std::chrono::steady_clock::now();
    FrameStats stats;

    // Drop components that left the document.
    std::unordered_set<ComponentId> present;
    present.reserve(doc.size());
    for (const Component& c : doc.components()) present.insert(c.id);
    std::erase_if(cache_, [&](const auto& item) { return !present.contains(item.first); });

    struct Job {
        Entry* entry;
        const GeneratorInputs* inputs;
        Result<void> result;
    };
    std::vector<Job> jobs;
    for (const Component& c : doc.components()) {
        Entry& entry = cache_[c.id];
        Result<Component> evaluated = evaluateAt(c, c.track, frame);
        if (!evaluated) {
            entry.evaluationError = evaluated.error().message;
            ++stats.failed;
            continue;
        }
        entry.evaluationError.reset();
        GeneratorInputs inputs{evaluated->kind, {}, {}};
        if (inputs.kind == ComponentKind::Lathe) {
            inputs.lathe = std::move(evaluated->lathe);
        } else {
            inputs.sweep = std::move(evaluated->sweep);
        }
        if (entry.attempted && *entry.attempted == inputs) {
            // Same inputs as the last attempt: its mesh (or its generation error) still holds.
            if (entry.generationError) {
                ++stats.failed;
            } else {
                ++stats.reused;
            }
            continue;
        }
        entry.attempted = std::move(inputs);
        jobs.push_back(Job{&entry, &*entry.attempted, {}});
    }

    auto run = [](Job& job) {
        const GeneratorInputs& in = *job.inputs;
        job.result = in.kind == ComponentKind::Lathe ? generateLathe(in.lathe, job.entry->mesh)
                                                     : generateSweep(in.sweep, job.entry->mesh);
    };
    const std::size_t workers = std::min<std::size_t>(std::max(threads, 1u), jobs.size());
    if (workers <= 1) {
        for (Job& job : jobs) run(job);
    } else {
        std::atomic<std::size_t> next{0};
        auto work = [&] {
            for (std::size_t i = next.fetch_add(1, std::memory_order_relaxed); i < jobs.size();
                 i = next.fetch_add(1, std::memory_order_relaxed)) {
                run(jobs[i]);
            }
        };
        std::vector<std::thread> pool;
        pool.reserve(workers - 1);
        for (std::size_t t = 1; t < workers; ++t) pool.emplace_back(work);
        work();
        for (std::thread& t : pool) t.join();
    }

    for (Job& job : jobs) {
        if (job.result) {
            job.entry->hasMesh = true;
            job.entry->generationError.reset();
            ++stats.regenerated;
            stats.verticesGenerated += job.entry->mesh.vertexCount();
        } else {
            job.entry->generationError = job.result.error().message;
            ++stats.failed;
        }
    }

    stats.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    return stats;
}

const Mesh* Evaluator::mesh(ComponentId id) const {
    auto it = cache_.find(id);
    return it == cache_.end() || !it->second.hasMesh ? nullptr : &it->second.mesh;
}

const std::string* Evaluator::error(ComponentId id) const {
    auto it = cache_.find(id);
    if (it == cache_.end()) return nullptr;
    const Entry& entry = it->second;
    if (entry.evaluationError) return &*entry.evaluationError;
    return entry.generationError ? &*entry.generationError : nullptr;
}

}  // namespace sf
