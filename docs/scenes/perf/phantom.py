# 512³ uint16 CT-like phantom: air 0, soft-tissue ellipsoid ~1000, skull shell ~2500, three inner spheres, smooth gradient
import numpy as np, sys
out=sys.argv[1]; n=int(sys.argv[2]) if len(sys.argv)>2 else 512
with open(out,'wb') as f:
    f.write(b"# AVS field file\nndim=3\ndim1=%d\ndim2=%d\ndim3=%d\nnspace=3\nveclen=1\ndata=short\nfield=uniform\n"%(n,n,n))
    f.write(b"\x0c\x0c")
    y,x=np.mgrid[0:n,0:n].astype(np.float32)
    c=(n-1)/2
    for z in range(n):
        X=(x-c)/(0.42*n); Y=(y-c)/(0.36*n); Z=(z-c)/(0.45*n)
        r=np.sqrt(X*X+Y*Y+Z*Z)
        v=np.zeros((n,n),np.float32)
        v=np.where(r<1.0, 1000+200*np.sin(6*X)*np.cos(5*Y), v)
        v=np.where((r>0.9)&(r<1.0), 2500, v)
        for (sx,sy,sz,rad,val) in [(0.3,0.2,0.1,0.15,1800),(-0.3,-0.1,0.2,0.12,600),(0.0,0.3,-0.3,0.1,3000)]:
            d=np.sqrt((X-sx)**2+(Y-sy)**2+(Z-sz)**2)
            v=np.where(d<rad, val, v)
        f.write(v.astype('<u2').tobytes())
