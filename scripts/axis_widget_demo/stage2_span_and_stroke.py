import json, math

class V(tuple):
    def __new__(c,*a): return tuple.__new__(c,a[0] if len(a)==1 else a)
    def __add__(a,b): return V([x+y for x,y in zip(a,b)])
    def __sub__(a,b): return V([x-y for x,y in zip(a,b)])
    def __mul__(a,k): return V([x*k for x in a])
    __rmul__=__mul__
    def __matmul__(a,b): return sum(x*y for x,y in zip(a,b))
    def tolist(a): return list(a)
def cross(a,b): return V(a[1]*b[2]-a[2]*b[1],a[2]*b[0]-a[0]*b[2],a[0]*b[1]-a[1]*b[0])
def norm(a): return math.sqrt(a@a)
class np:
    @staticmethod
    def array(x): return V(list(x))
    @staticmethod
    def zeros(n): return [0.0]*n
    cross=staticmethod(cross)
    class linalg:
        norm=staticmethod(norm)
d=json.load(open('doc.json'))
cam=[e for e in d['events'] if e.get('type')=='camera'][0]
m=json.load(open('model.json'))
P=np.array(m['tool_state']['auto.selection']['value']['point'])
eye=np.array(cam['eye']); tgt=np.array(cam['target']); up=np.array(cam['up'])
W,H=cam['viewport']; fov=math.radians(cam['fov_y_deg'])
fwd=(tgt-eye)*(1/norm(tgt-eye)); right=cross(fwd,up); right=right*(1/norm(right)); tup=cross(right,fwd)
f=H/(2*math.tan(fov/2))
def proj(p):
    d=p-eye; z=d@fwd
    return np.array([W/2+f*(d@right)/z, H/2-f*(d@tup)/z])
def tip(p,axis):
    z=(p-eye)@fwd; L=80*z/f
    e=[0.0,0.0,0.0]; e[axis]=1.0
    return proj(p+V(e)*L)
o=proj(P)
print("origin px",o)
ty=tip(P,1); tz=tip(P,2)
pa=o+0.6*(ty-o); pb=o+0.6*(tz-o)
s0=pa+0.3*(pa-pb); s1=pb+0.3*(pb-pa)
# Auto-tumble off (key a): the known curve is projected into the view the span is drawn in.
ev=[{"type":"key","key":"a"},{"type":"key","key":"6"}]
def stroke(pts):
    out=[{"type":"mouse_down","x":float(pts[0][0]),"y":float(pts[0][1]),"button":"left"}]
    for p in pts[1:]:
        out.append({"type":"mouse_move","x":float(p[0]),"y":float(p[1])})
    out.append({"type":"mouse_up","x":float(pts[-1][0]),"y":float(pts[-1][1]),"button":"left"})
    return out
# span: 40 samples, slows at the end
n=40
span=[s0+(s1-s0)*(10*t**3-15*t**4+6*t**5) for t in [i/(n-1) for i in range(n)]]
ev+=stroke(span)
ev.append({"type":"wait","frames":10})
# a known curve in the plane x = P.x
curve=[P+V(0.0, 0.15+0.45*math.sin(math.pi*u), -0.9+1.8*u) for u in [i/69 for i in range(70)]]
ev+=stroke([proj(c) for c in curve])
ev.append({"type":"wait","frames":10})
ev.append({"type":"key","key":"s","mods":["ctrl"]})
ev.append({"type":"wait","frames":3})
json.dump({"skein_input":1,"events":ev},open("s2.json","w"))
json.dump({"curve":[c.tolist() for c in curve]},open("truth.json","w"))
