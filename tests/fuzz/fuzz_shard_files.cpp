// The readers of shard folders (pourpack/shards.hpp): byte 0 picks one, the
// rest is its input. 0: shard.json (read_shard_manifest), 1: a record line
// (parse_run_record), 2: a study key's generate options
// (generate_options_from_key). An accepted manifest is a shard I of K with
// its block of tasks and writes back and reads back the same; an accepted
// record or key writes back to text that reads back to the same text.
#include <string>
#include <string_view>

#include "fuzz_support.hpp"
#include "pourpack/shards.hpp"

using namespace pourpack;

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
    if (size == 0) return 0;
    static const std::string path = fuzz::scratch("shard.json");
    static const std::string again = fuzz::scratch("shard-again.json");
    const std::string_view text(reinterpret_cast<const char*>(data) + 1, size - 1);
    switch (data[0] % 3) {
        case 0: {
            fuzz::write_file(path, data + 1, size - 1);
            ShardManifest m;
            if (!fuzz::accepts(path, [&] { m = read_shard_manifest(path); })) return 0;
            FUZZ_CHECK(m.shard.index >= 1 && m.shard.index <= m.shard.count);
            FUZZ_CHECK(m.indices == shard_tasks(m.tasks, m.shard));
            FUZZ_CHECK(m.study == "ensemble" || m.study == "sweep");
            const std::string written = shard_manifest_json(m);
            fuzz::write_file(again, reinterpret_cast<const std::uint8_t*>(written.data()), written.size());
            const ShardManifest b = read_shard_manifest(again);
            FUZZ_CHECK(b.key == m.key && b.indices == m.indices && b.tasks == m.tasks && b.version == m.version);
            break;
        }
        case 1: {
            RunRecord r{};
            if (!fuzz::accepts("records/x:7", [&] { r = parse_run_record(text, "records/x", 7); })) return 0;
            const std::string line = run_record_line(r);
            FUZZ_CHECK(line.find('\n') == std::string::npos);
            FUZZ_CHECK(run_record_line(parse_run_record(line, "again", 1)) == line);
            break;
        }
        default: {
            GenerateOptions g;
            if (!fuzz::accepts("key.json", [&] { g = generate_options_from_key(text, "key.json"); })) return 0;
            const std::string key = generate_key_json(g);
            FUZZ_CHECK(generate_key_json(generate_options_from_key(key, "again")) == key);
        }
    }
    return 0;
}
