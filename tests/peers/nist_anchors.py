"""Anchor values of the `curve` error model (crates/v2x-core/src/phy/error_rate.rs),
computed independently of the Rust code: NIST's coded-OFDM bounds (Pei and Henderson,
"Validation of OFDM error rate model in ns-3", 2010) written out term by term with
Python's math.erfc. Run: python3 tests/peers/nist_anchors.py
"""
from math import erfc, sqrt, log1p, exp
def db(x): return 10**(x/10)
def ber(mod, g):
    return {'bpsk':0.5*erfc(sqrt(g)),'qpsk':0.5*erfc(sqrt(g/2)),'16':0.75*0.5*erfc(sqrt(g/10)),'64':7/12*0.5*erfc(sqrt(g/42))}[mod]
H=[(10,36),(12,211),(14,1404),(16,11633),(18,77433),(20,502690),(22,3322763),(24,21292910),(26,134365911)]
T=[(6,3),(7,70),(8,285),(9,1276),(10,6160),(11,27128),(12,117019),(13,498860),(14,2103891),(15,8784123)]
Q=[(5,42),(6,201),(7,1492),(8,10469),(9,62935),(10,379644),(11,2253373),(12,13073811),(13,75152755),(14,428005675)]
def coded(rate,p):
    D=sqrt(4*p*(1-p))
    tab,b={'1/2':(H,1),'2/3':(T,2),'3/4':(Q,3)}[rate]
    return min(1.0, sum(c*D**d for d,c in tab)/(2*b))
def chunk(mod,rate,g,n):
    pe=coded(rate,ber(mod,g)); return (1-pe)**n
def frame(mod,rate,g,B): return chunk('bpsk','1/2',g,24)*chunk(mod,rate,g,16+8*B+6)
print(repr(ber('bpsk',1.0)), repr(ber('qpsk',1.0)), repr(ber('16',db(10))), repr(ber('64',db(10))))
print(repr(coded('1/2',1e-2)), repr(coded('2/3',1e-2)), repr(coded('3/4',1e-2)))
for x in (4.0,5.0,6.0): print(x, repr(frame('qpsk','1/2',db(x),300)))
for x in (5.5,6.0,6.5,7.0): print(x, repr(frame('qpsk','1/2',db(x),300)))
