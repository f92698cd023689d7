import sys; sys.path.insert(0,'/work/main/src'); sys.path.insert(0,'/tmp/cf')
import numpy as np
from shadelab.gl import matrix as mx
from shadelab.raster.kernels import rasterize, VisBuffer
from shadelab.testing import mesa
import c1
f32=np.float32; f64=np.float64
def fma(a,b,c):  # float32 fused multiply-add emulated in float64
    return (f64(a)*f64(b)+f64(c)).astype(f32) if isinstance(a,np.ndarray) else f32(f64(a)*f64(b)+f64(c))

def sphere_verts(slices, stacks):
    th = np.linspace(0, np.pi, stacks+1); ph = np.linspace(0, 2*np.pi, slices+1)
    strips=[]
    for i in range(stacks):
        V=[];C=[]
        for j in range(slices+1):
            for t in (th[i], th[i+1]):
                C.append((0.5+0.5*np.sin(3*t+ph[j]), 0.5+0.5*np.cos(2*ph[j]), (t/np.pi)))
                V.append((1.5*np.sin(t)*np.cos(ph[j]), 1.5*np.cos(t), 1.5*np.sin(t)*np.sin(ph[j])))
        strips.append((np.array(V,f32), np.array(C,f32)))
    return strips

def run(W, H, slices, stacks, persp, order, vp_fma, clip_fma):
    I=mx.IDENTITY
    P = mx.matmul(I, mx.perspective(40, 4/3, 1, 20)) if persp else mx.matmul(I, mx.ortho(-2,2,-1.5,1.5,1,20))
    MV = mx.matmul(I, mx.look_at((0,0,5),(0,0,0),(0,1,0))); MV = mx.translate(MV, 0,0,-5)
    MVP = mx.matmul(P, MV)
    allV=[];allC=[];faces=[]
    base=0
    for V,C in sphere_verts(slices, stacks):
        n=len(V)
        for k in range(0, n-3, 2):
            a,b,c,d = base+k, base+k+1, base+k+2, base+k+3
            if order=='draw': faces += [(c,a,d),(a,b,d)]
            else: faces += [(a,b,d),(a,d,c)]
        allV.append(V); allC.append(C); base+=n
    V=np.concatenate(allV); C=np.concatenate(allC); F=np.array(faces)
    V4=np.hstack([V, np.ones((len(V),1),f32)])
    if clip_fma:
        clip = MVP[:,0]*V4[:,0:1]
        for k in (1,2,3): clip = fma(MVP[:,k], V4[:,k:k+1], clip)
    else:
        clip = ((MVP[:,0]*V4[:,0:1] + MVP[:,1]*V4[:,1:2]) + MVP[:,2]*V4[:,2:3]) + MVP[:,3]*V4[:,3:4]
    clip=clip.astype(f32)
    oow = (f32(1)/clip[:,3]).astype(f32)
    sx, tx = f32(W/2), f32(W/2); sy, ty = f32(H/2), f32(H/2)
    if vp_fma:
        xw = fma(clip[:,0]*oow, sx, tx); yw = fma(clip[:,1]*oow, sy, ty)
    else:
        xw = (clip[:,0]*oow)*sx + tx; yw = (clip[:,1]*oow)*sy + ty
    # rasterize with lead's kernel for coverage (using our clip coords)
    vis, verts = rasterize(clip.astype(f64), F, W, H, depth_test=True)
    tri = vis.tri
    out = np.zeros((H,W,3), f32)
    ys, xs = np.nonzero(tri>=0)
    t = tri[ys,xs]
    i0,i1,i2 = F[t,0],F[t,1],F[t,2]
    x0c = xw[i0]-f32(0.5); y0c = yw[i0]-f32(0.5)
    dx01 = xw[i0]-xw[i1]; dy01 = yw[i0]-yw[i1]; dx20 = xw[i2]-xw[i0]; dy20 = yw[i2]-yw[i0]
    e = dx01*dy20; f_ = dy01*dx20; ooa = f32(1)/(e-f_)
    dx20o, dy20o, dx01o, dy01o = dx20*ooa, dy20*ooa, dx01*ooa, dy01*ooa
    def plane(a0,a1,a2):
        da01 = a0-a1; da20 = a2-a0
        dadx = da01*dy20o - da20*dy01o
        dady = da20*dx01o - da01*dx20o
        a_0 = a0 - (dadx*x0c + dady*y0c)
        return a_0, dadx, dady
    xf=xs.astype(f32); yf=ys.astype(f32)
    w0,wdx,wdy = plane(oow[i0],oow[i1],oow[i2])
    wi = fma(wdy, yf, fma(wdx, xf, w0))
    for ch in range(3):
        a0,a1,a2 = C[i0,ch],C[i1,ch],C[i2,ch]
        if persp or True:
            a0,a1,a2 = a0*oow[i0], a1*oow[i1], a2*oow[i2]
        p0,pdx,pdy = plane(a0,a1,a2)
        ai = fma(pdy, yf, fma(pdx, xf, p0))
        ai = ai * (f32(1)/wi)
        out[ys,xs,ch] = ai
    img = np.rint(np.clip(out,0,1)*f32(255)).astype(np.uint8)
    return img, tri>=0

if __name__=='__main__':
    for persp in (False, True):
        ref = mesa.render(c1.colored_sphere, 128, 96, args=(24,16,persp))
        for order in ('draw','mine'):
            for vpf in (False, True):
              for cf in (False, True):
                img, cov = run(128,96,24,16,persp,order,vpf,cf)
                d = np.abs(img.astype(int)-ref[...,:3].astype(int)).max(-1)
                print(persp, order, 'vpfma',vpf,'clipfma',cf, 'identical', (d[cov]==0).mean(), 'covmismatch', (cov!=(ref[...,3]>0)).sum())
