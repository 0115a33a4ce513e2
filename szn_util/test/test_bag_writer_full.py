"""The bag writer on a full disk: at whatever byte the file refuses more (a file-size
limit stands in for ENOSPC), the bag ends readable at its last complete chunk, holding
exactly the messages it says it kept."""
from __future__ import annotations

import json
import subprocess
import sys
from pathlib import Path

# In a child process (the file-size limit is the process's): one bag per limit, written
# until the writer refuses, with chunks of about 1 kB; prints what each write reported.
CHILD = r'''
import json, resource, sys
from pathlib import Path
from szn_util.bag import BagError
from szn_util.bag.mcap_writer import BagWriter
folder, limits = Path(sys.argv[1]), [int(x) for x in sys.argv[2:]]
out = {}
for limit in limits:
    resource.setrlimit(resource.RLIMIT_FSIZE, (limit, resource.RLIM_INFINITY))
    writer = BagWriter(folder / f'{limit}.mcap', compression='none', chunk_size=1000)
    error = ''
    try:
        writer.add_topic('/t', 'std_msgs/msg/String', 'string data\n')
        for k in range(400):
            writer.write('/t', bytes(4) + f'{k:04d}'.encode() + bytes(92), 1000 + k)
        writer.close()
    except BagError as exc:
        error = str(exc)
    resource.setrlimit(resource.RLIMIT_FSIZE, (resource.RLIM_INFINITY,) * 2)
    out[limit] = {'error': error, 'kept': sum(writer.saved.values()) if error else 400}
print(json.dumps(out))
'''


def test_at_any_limit_the_bag_ends_readable_with_what_it_kept(tmp_path: Path) -> None:
    from mcap.reader import make_reader
    from szn_util.bag.mcap_io import BagReader
    # every 53 bytes from a bag that holds nothing to one that fits whole (67.8 kB), and
    # byte by byte around the end of the whole bag, where the summary and footer go
    limits = list(range(300, 66_000, 53)) + list(range(66_000, 68_000, 7))
    proc = subprocess.run([sys.executable, '-c', CHILD, str(tmp_path), *map(str, limits)],
                          capture_output=True, text=True, timeout=300)
    assert proc.returncode == 0, proc.stderr[-3000:]
    report = {int(k): v for k, v in json.loads(proc.stdout).items()}
    full = [limit for limit in limits if not report[limit]['error']]
    assert full and min(full) > 67_000                 # the whole bag takes 67.8 kB
    assert any(0 < report[limit]['kept'] < 400 for limit in limits)
    for limit in limits:
        bag, kept = tmp_path / f'{limit}.mcap', report[limit]['kept']
        assert bag.stat().st_size <= limit
        if report[limit]['error']:
            assert 'File too large' in report[limit]['error']
            assert f': {kept} messages kept, ' in report[limit]['error']
        if bag.stat().st_size == 0:                    # not even the header fitted
            assert kept == 0
            continue
        with open(bag, 'rb') as f:                     # the reference reader, no error
            got = [m.data for _, _, m in make_reader(f).iter_messages()]
        assert len(got) == kept, limit
        assert [int(d[4:8]) for d in got] == list(range(kept)), limit
        with BagReader(bag) as reader:                 # no --recover
            assert reader.summary.message_count == kept and not reader.damage, limit
            if kept:
                rosbag2 = reader.summary.rosbag2
                assert rosbag2 is None or rosbag2.topics[0].message_count == kept, limit
