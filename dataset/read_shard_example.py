# The numpy-only shard reader of docs/dataset.md ("Reading from Python"), kept here so a test
# (shard_test.cc, PythonReadsShards) runs it. Usage: /usr/bin/python3 read_shard_example.py SHARD
import numpy as np, zlib, sys
H = np.dtype([('magic','S4'),('beams','<u4'),('h','<u4'),('w','<u4'),('runs','<u4'),('nfeat','<u4'),('name_len','<u4'),('run_id','<u4'),('step','<u4'),('split','<i4'),('range_min','<f4'),('range_max','<f4'),('sec','<u4',6),('res','<f8'),('time','<f8'),('true_pose','<f8',3),('est_pose','<f8',3),('sensor_pose','<f8',3)])
F = np.dtype([('cls','u1'),('has_door','u1'),('pad','<u2'),('label','<i4'),('pos','<f8',2),('jamb_a','<f8',2),('jamb_b','<f8',2),('panel_deg','<f4'),('pad2','<u4')])
b = open(sys.argv[1], 'rb').read()
idx = np.frombuffer(b, [('off','<u8'),('size','<u4'),('crc','<u4')], np.frombuffer(b, '<u4', 1, 12)[0], 32)
for k, (off, size, crc) in enumerate(idx):
    assert zlib.crc32(b[off:off + size]) == crc, f'frame {k}: checksum mismatch'
    h = np.frombuffer(b, H, 1, off)[0]; s = off + h['sec']
    ranges, angles = np.frombuffer(b, '<f4', h['beams'], s[0]), np.frombuffer(b, '<f4', h['beams'], s[1])
    gmap = np.repeat(np.frombuffer(b, 'i1', h['runs'], s[2]), np.frombuffer(b, '<u2', h['runs'], s[3])).reshape(h['h'], h['w'])
    feats = np.frombuffer(b, F, h['nfeat'], s[4])
    print(k, b[s[5]:s[5] + h['name_len']].decode(), h['true_pose'], gmap.shape, (gmap == 100).sum(), feats['cls'], feats['pos'][:1])
