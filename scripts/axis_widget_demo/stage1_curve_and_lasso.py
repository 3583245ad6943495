import json, math
ev=[{"type":"key","key":"6"}]
def stroke(pts):
    out=[{"type":"mouse_down","x":pts[0][0],"y":pts[0][1],"button":"left"}]
    for p in pts[1:]:
        out.append({"type":"mouse_move","x":p[0],"y":p[1]})
    out.append({"type":"mouse_up","x":pts[-1][0],"y":pts[-1][1],"button":"left"})
    return out
# a design arc
arc=[(500+600*t, 560-140*math.sin(math.pi*t)) for t in [i/59 for i in range(60)]]
ev+=stroke(arc)
ev.append({"type":"wait","frames":10})
cx,cy=800,420
lasso=[(cx+28*math.cos(2*math.pi*t-1.3), cy+24*math.sin(2*math.pi*t-1.3)) for t in [i/26 for i in range(28)]]
ev+=stroke(lasso)
ev.append({"type":"wait","frames":5})
ev.append({"type":"key","key":"s","mods":["ctrl"]})
ev.append({"type":"wait","frames":3})
json.dump({"skein_input":1,"events":ev},open("s1.json","w"))
