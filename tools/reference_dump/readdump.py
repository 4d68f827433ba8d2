"""Tiny reader for full dump files: returns dict name -> (etype, {raw: [vals]}) and matrices."""
def read(path):
    Q, M, S, H = {}, {}, {}, {}
    cur = None
    for line in open(path):
        t = line.split()
        if not t: continue
        if t[0] == 'quantity':
            if t[2] == 'throws': Q[t[1]] = ('throws', ' '.join(t[3:])); cur = None; continue
            cur = {}; Q[t[1]] = (t[2], cur); kind = 'q'; continue
        if t[0] == 'matrix':
            if t[2] == 'throws': M[t[1]] = ('throws', ' '.join(t[3:])); cur = None; continue
            cur = {}; M[t[1]] = ((int(t[2]), int(t[3]), t[5]), cur); kind = 'm'; continue
        if t[0] == 'scalar': S[t[1]] = t[2]; cur = None; continue
        if t[0] == 'h': H[int(t[1])] = [int(x) for x in t[2:]]
        if cur is None: continue
        if t[0] in ('note', 'end', 'summary', 'summary_matrix'): cur = None; continue
        if kind == 'q': cur[int(t[0])] = [float(x) for x in t[1:]] if t[1] != 'throws' else None
        else: cur[(int(t[0]), int(t[1]))] = [float(x) for x in t[2:]]
    return Q, M, S, H
