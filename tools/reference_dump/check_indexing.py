#!/usr/bin/env python3
"""Check the numbering rules of docs/CONVENTIONS.md (Meshes) indexing rules against full connectivity dumps.
usage: check_indexing.py <mesh file> <full dump file>"""
import struct, sys, os


def read_polys(path):
    ext = path.rsplit('.', 1)[1].lower()
    polys, nv = [], 0
    if ext == 'obj':
        for line in open(path):
            t = line.split()
            if not t: continue
            if t[0] == 'v': nv += 1
            if t[0] == 'f':
                polys.append([int(x.split('/')[0]) - 1 for x in t[1:]])
    elif ext == 'ply':
        data = open(path, 'rb').read()
        hdr_end = data.index(b'end_header\n') + len(b'end_header\n')
        hdr = data[:hdr_end].decode().split('\n')
        assert 'binary_little_endian' in hdr[1]
        nv = int([l for l in hdr if l.startswith('element vertex')][0].split()[2])
        nf = int([l for l in hdr if l.startswith('element face')][0].split()[2])
        props = [l for l in hdr if l.startswith('property')]
        assert props[:3] == ['property float x', 'property float y', 'property float z'] and len(props) == 4
        off = hdr_end + nv * 12
        for _ in range(nf):
            k = data[off]; off += 1
            polys.append(list(struct.unpack_from('<%di' % k, data, off))); off += 4 * k
    else:
        return None, None
    return polys, nv


def parse_dump(path):
    D = {'h': {}, 'v': {}, 'e': {}, 'f': {}, 'bl': {}, 'vout': {}, 'hdr': {}}
    for line in open(path):
        t = line.split()
        if not t: continue
        if t[0] in ('h', 'v', 'e', 'f', 'bl', 'vout'):
            D[t[0]][int(t[1])] = [int(x) for x in t[2:]]
        elif t[0] in ('quantity', 'matrix'):
            break
        elif len(t) == 2:
            D['hdr'][t[0]] = t[1]
    return D


def main(meshfile, dumpfile):
    polys, nv = read_polys(meshfile)
    D = parse_dump(dumpfile)
    errs = []
    def check(c, msg):
        if not c: errs.append(msg)
    if 'nVertices' not in D['hdr']:
        print(os.path.basename(dumpfile), 'no mesh (load threw)'); return 0
    manifold = D['hdr']['mode'] == 'manifold'
    check(int(D['hdr']['nVertices']) == nv, 'vertex count differs from file (unused vertices stripped?)')
    H = D['h']  # h: next twin sibling vertex edge face orientation isInterior
    nxt = lambda h: H[h][0]; tw = lambda h: H[h][1]; sib = lambda h: H[h][2]
    vert = lambda h: H[h][3]; edge = lambda h: H[h][4]; face = lambda h: H[h][5]
    ori = lambda h: H[h][6]; interior = lambda h: H[h][7]
    tip = lambda h: vert(nxt(h))
    # faces: f.halfedge() is side poly[0]->poly[1], next() walks the polygon in order
    for fi, poly in enumerate(polys):
        h = D['f'][fi][0]
        seq = []
        for _ in range(len(poly)):
            seq.append(vert(h)); h = nxt(h)
        check(h == D['f'][fi][0] and seq == poly, 'face %d: walk %s != input %s' % (fi, seq, poly))
    # expected halfedge / edge numbering
    if manifold:
        key = {}
        ne = 0
        for fi, poly in enumerate(polys):
            for s in range(len(poly)):
                a, b = poly[s], poly[(s + 1) % len(poly)]
                if (b, a) in key:
                    exp = key[(b, a)] ^ 1
                else:
                    exp = 2 * ne; key[(a, b)] = exp; ne += 1
                check(vert(exp) == a and tip(exp) == b and face(exp) == fi and interior(exp) == 1,
                      'M side f%d s%d expected h%d' % (fi, s, exp))
        for e, (h,) in D['e'].items():
            check(h == 2 * e, 'M e%d.halfedge=%d' % (e, h))
        for h in H:
            check(tw(h) == h ^ 1 and edge(h) == h // 2 and ori(h) == (h % 2 == 0), 'M implicit twin h%d' % h)
    else:
        hi = 0
        ekey = {}
        for fi, poly in enumerate(polys):
            for s in range(len(poly)):
                a, b = poly[s], poly[(s + 1) % len(poly)]
                k = (min(a, b), max(a, b))
                if k not in ekey: ekey[k] = (len(ekey), hi)
                e, h0 = ekey[k]
                check(vert(hi) == a and tip(hi) == b and face(hi) == fi and edge(hi) == e,
                      'G side f%d s%d: h%d' % (fi, s, hi))
                check(D['e'][e][0] == h0, 'G e%d.halfedge %d != %d' % (e, D['e'][e][0], h0))
                check(ori(hi) == (vert(hi) == vert(h0)), 'G orientation h%d' % hi)
                check(interior(hi) == 1, 'G interior h%d' % hi)
                hi += 1
        check(hi == len(H), 'G halfedge count')
    # v.halfedge(): outgoing halfedge at the last corner in input order
    last = {}
    for fi, poly in enumerate(polys):
        for s in range(len(poly)):
            last[poly[s]] = (fi, s)
    # index of (face, side) -> halfedge
    fs2h = {}
    for fi, poly in enumerate(polys):
        h = D['f'][fi][0]
        for s in range(len(poly)):
            fs2h[(fi, s)] = h; h = nxt(h)
    nbv = 0
    for v, (hv,) in D['v'].items():
        exp = fs2h[last[v]]
        if manifold:
            # boundary vertex: the interior halfedge out of v whose twin is exterior
            outs = [h for h in H if vert(h) == v and interior(h) and not interior(tw(h))]
            if outs:
                nbv += 1
                check(len(outs) == 1 and hv == outs[0], 'M boundary v%d.halfedge=%d expected %s' % (v, hv, outs))
                continue
        check(hv == exp, 'v%d.halfedge=%d expected %d' % (v, hv, exp))
    # outgoing walk
    for v, seq in D['vout'].items():
        if manifold:
            h = D['v'][v][0]; exp = []
            while True:
                exp.append(h); h = nxt(tw(h))
                if h == D['v'][v][0]: break
        else:
            lst = sorted(h for h in H if vert(h) == v)
            i = lst.index(D['v'][v][0]); exp = lst[i:] + lst[:i]
        check(seq == exp, 'vout v%d %s expected %s' % (v, seq, exp))
    # boundary loops
    if manifold:
        seen = set(); expbl = []
        for h in sorted(H):
            if not interior(h) and h not in seen:
                expbl.append(h)
                g = h
                while True:
                    seen.add(g); g = nxt(g)
                    if g == h: break
        got = [D['bl'][i][0] for i in sorted(D['bl'])]
        check(got == expbl, 'boundary loops %s expected %s' % (got, expbl))
        # exterior next runs opposite: tip of exterior h's next == ... i.e. next(h).vertex()==tip(h), and
        # h ext with twin t interior: h goes tip(t)->tail(t)
        for h in H:
            if not interior(h):
                check(vert(nxt(h)) == vert(tw(h)), 'exterior next h%d' % h)
                check(not interior(nxt(h)), 'exterior next leaves the loop h%d' % h)
    print('%s: %d faces, %d halfedges, %d boundary verts, %s' %
          (os.path.basename(dumpfile), len(polys), len(H), nbv, 'OK' if not errs else '%d ERRORS' % len(errs)))
    for e in errs[:15]: print('   ', e)
    return 1 if errs else 0


if __name__ == '__main__':
    sys.exit(main(sys.argv[1], sys.argv[2]))
