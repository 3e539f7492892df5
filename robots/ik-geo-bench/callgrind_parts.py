"""The closed-form IK profile by part in docs/performance.md: instruction
counts of one function of a callgrind profile (--dump-instr=yes)
split by part, from each instruction's inline chain (addr2line -i): an
instruction counts for every part one of its frames belongs to (inclusive),
and for the first part found from the innermost frame out (exclusive, so the
exclusive column sums to the total). A call's inclusive cost goes with the
callee's name."""
import re, sys, collections, subprocess

def parse(path, suffix):
    names = {}
    fn = None; callee = None; pending = False
    last = [0, 0]
    per_addr = collections.Counter(); calls = collections.Counter()
    for line in open(path):
        line = line.rstrip('\n')
        if not line or line[0] == '#': continue
        key = line.split('=', 1)[0] if '=' in line[:6] else None
        if key in ('fn', 'cfn'):
            m = re.match(r'\((\d+)\)(?: (.*))?', line.split('=', 1)[1])
            if m.group(2) is not None: names[m.group(1)] = m.group(2)
            n = names[m.group(1)]
            if key == 'fn': fn = n
            else: callee = n
            continue
        if key == 'calls': pending = True; continue
        if key: continue
        if re.match(r'^[0-9+\-*]', line):
            toks = line.split()
            vals = []
            for k, t in enumerate(toks[:2]):
                if t == '*': v = last[k]
                elif t[0] in '+-': v = last[k] + int(t, 0)
                else: v = int(t, 0)
                vals.append(v)
            last[:] = vals
            ir = int(toks[2]) if len(toks) > 2 else 0
            if fn is not None and fn.endswith(suffix):
                if pending: calls[callee] += ir
                else: per_addr[vals[0]] += ir
            pending = False
    return per_addr, calls

PARTS = [  # (part, regex on 'name @ file:line'), checked innermost first
    ('atan2', r'^atan2'),
    ('sqrt', r'^sqrt @'),
    ('sin_cos', r'sin_cos'),
    ('solution set: initialisation', r'^(empty|empty_holding)<.* @ solutions\.rs'),
    ('solution set: pushes', r'^(push|insert|push_holding|push_wrapped|inserted)\b.* @ solutions\.rs'),
    ('subproblems', r'^(rotation_to_point|cosine_roots|two_rotations|roots|elbows|get|one|negated|indices)\b.* @ kernels\.rs'),
    ('angle wraps', r'^(wrapped|half_turned)\b.* @ kernels\.rs'),
    ('target check', r'^solvable\b'),
]

def main(binary, path, suffix):
    per_addr, calls = parse(path, suffix)
    addrs = sorted(per_addr)
    out = subprocess.run(['addr2line', '-f', '-i', '-C', '-a', '-e', binary] + [hex(a) for a in addrs],
                         capture_output=True, text=True).stdout.split('\n')
    chains = {}; cur = None
    i = 0
    while i < len(out):
        l = out[i]
        if l.startswith('0x'):
            cur = int(l, 16); chains[cur] = []; i += 1; continue
        if cur is not None and l:
            where = out[i + 1] if i + 1 < len(out) else ''
            chains[cur].append(l + ' @ ' + where.rsplit('/', 1)[-1])  # name @ file:line
            i += 2; continue
        i += 1
    inclusive = collections.Counter(); exclusive = collections.Counter()
    total = sum(per_addr.values()) + sum(calls.values())
    for a, ir in per_addr.items():
        frames = chains.get(a, [])
        found = []
        for f in frames:  # innermost first
            for part, rx in PARTS:
                if re.search(rx, f) and part not in found:
                    found.append(part)
        for part in found: inclusive[part] += ir
        exclusive[found[0] if found else 'the rest: turns, dot and cross products, branches'] += ir
    for c, ir in calls.items():
        part = next((p for p, rx in PARTS if re.search(rx, c)), 'call ' + c)
        inclusive[part] += ir; exclusive[part] += ir
    n = 256
    print(f'{suffix}: {total/n:.0f} instructions per target')
    print('| part | inclusive | exclusive |')
    for part, _ in PARTS + [('the rest: turns, dot and cross products, branches', '')]:
        print(f'| {part} | {inclusive[part]/n:.0f} | {exclusive[part]/n:.0f} |')
    for part in exclusive:
        if part.startswith('call '):
            print(f'| {part} | {inclusive[part]/n:.0f} | {exclusive[part]/n:.0f} |')

# python3 callgrind_parts.py <bench binary> <callgrind.out> 'ur5::Ur5>::analytic_ik'
main(*sys.argv[1:4])
