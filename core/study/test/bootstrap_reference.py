# An independent re-implementation of the documented bootstrap (docs/analysis.md) in plain Python:
# splitmix64 draws, groups resampled in order, linear-interpolated percentiles. Its output is
# written down in stats_test.cpp; run: python3 core/study/test/bootstrap_reference.py
M=(1<<64)-1
class R:
    def __init__(s,seed): s.s=seed
    def next(s):
        s.s=(s.s+0x9e3779b97f4a7c15)&M; z=s.s
        z=((z^(z>>30))*0xbf58476d1ce4e5b9)&M
        z=((z^(z>>27))*0x94d049bb133111eb)&M
        return z^(z>>31)
    def below(s,n):
        lim=M-(M%n)
        while True:
            r=s.next()
            if r<lim: return r%n
def q(x,p):
    x=sorted(x); pos=p*(len(x)-1); lo=int(pos); hi=min(lo+1,len(x)-1); return x[lo]+(pos-lo)*(x[hi]-x[lo])
g=[[1.0,4.0,2.5,8.0,3.0],[2.0,2.5,1.0]]
r=R(11); reps=[]
for _ in range(2000):
    d=[[gr[r.below(len(gr))] for _ in gr] for gr in g]
    reps.append(sum(d[0])/5-sum(d[1])/3)
print(repr(q(reps,0.025)),repr(q(reps,0.975)))
