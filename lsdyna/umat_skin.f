c     dermadyn's human-skin law as an LS-DYNA user material (umat41):
c     compressible Ogden (Hill volumetric form) inside Fung's QLV (Prony
c     series), times (1 - D) with irreversible damage on the largest
c     principal stretch, failing (failel) at the failure stretch. The
c     same equations as src/material/qlv_ogden_damage.* (docs/theory.md
c     sections 1-4), total form in the unrotated frame R^T sigma R.
c
c     Card (*MAT_USER_DEFINED_MATERIAL_MODELS, written by
c     `dermadyn material export-lsdyna SET`): MT = 41, IHYPER = 1 (F in
c     the history after the NHV variables, column by column: F11, F21,
c     F31, F12, F22, F32, F13, F23, F33), IFAIL = 1, IBULK = 1, IG = 2.
c
c     Constants cm (units of the deck; dermadyn: mm, ms, g, N, MPa):
c       cm(1)  bulk modulus K (time step, contact)
c       cm(2)  shear modulus G = 1/2 sum mu_j a_j
c       cm(3)  Poisson ratio nu of the Hill term, m = nu / (1 - 2 nu)
c       cm(4)  number of Ogden terms n (1-4)
c       cm(5..12)  mu_1, a_1, ..., mu_4, a_4
c       cm(13) number of Prony terms np (0-8)
c       cm(14..29) g_1, beta_1, ..., g_8, beta_8 (beta in 1/time)
c       cm(30..33) d1, d2, initiation stretch, failure stretch
c       cm(34..36) switches viscoelastic, damage, erosion (1 on, 0 off)
c     History (NHV = 6 + 6 np + 2):
c       hsv(1..6)  elastic stress, unrotated frame (xx yy zz yz xz xy)
c       hsv(7..)   Prony terms h_i, 6 each, same order
c       hsv(6np+7) largest principal stretch so far (initially 0: read
c                  as 1)
c       hsv(6np+8) damage D (output only)
c     Stress sig (LS-DYNA order): xx, yy, zz, xy, yz, zx.
      subroutine umat41(cm, eps, sig, epsp, hsv, dt1, capa, etype, tt,
     &                  temper, failel, crv, nnpcrv, cma, qmat, elsiz,
     &                  idele, reject)
      implicit none
      real*8 cm(*), eps(*), sig(*), epsp, hsv(*), dt1, capa, tt
      real*8 temper, crv(*), cma(*), qmat(3,3), elsiz
      integer nnpcrv(*)
      integer*8 idele
      logical failel, reject
      character*5 etype
      real*8 f(3,3), c(3,3), v(3,3), lam(3), tau(3), sn(6), s(6)
      real*8 h, decay, weight, x, ginf, d, dj, ldj, rmat(3,3)
      real*8 big, q, p, ma, rm, lamax, u(3,3), dum
      integer n, np, nhv, i, j, k, ih
c     Unused arguments of the interface (no strain increments, curves,
c     temperature or orientation are read).
      dum = eps(1) + epsp + capa + tt + temper + crv(1) + cma(1)
      dum = dum + qmat(1,1) + elsiz + dble(nnpcrv(1)) + dble(idele)
      if (etype .eq. 'xxxxx') dum = dum + 1.0d0
      reject = .false.
      n = nint(cm(4))
      np = nint(cm(13))
      nhv = 6 + 6 * np + 2
      do j = 1, 3
        do i = 1, 3
          f(i, j) = hsv(nhv + i + 3 * (j - 1))
        end do
      end do
      dj = f(1,1) * (f(2,2) * f(3,3) - f(2,3) * f(3,2))
     &   - f(1,2) * (f(2,1) * f(3,3) - f(2,3) * f(3,1))
     &   + f(1,3) * (f(2,1) * f(3,2) - f(2,2) * f(3,1))
      if (.not. (dj .gt. 0.0d0)) then
        reject = .true.
        return
      end if
c     C = F^T F and its eigen-decomposition C = V diag(lam^2) V^T.
      do j = 1, 3
        do i = 1, 3
          c(i, j) = f(1,i) * f(1,j) + f(2,i) * f(2,j) + f(3,i) * f(3,j)
        end do
      end do
      call skin_jacobi(c, lam, v)
      ldj = 0.0d0
      do k = 1, 3
        lam(k) = sqrt(lam(k))
        ldj = ldj + log(lam(k))
      end do
c     Ogden-Hill principal Kirchhoff stress: sum mu (l_k^a - J^(-m a)).
      rm = cm(3) / (1.0d0 - 2.0d0 * cm(3))
      do k = 1, 3
        tau(k) = 0.0d0
      end do
      do j = 1, n
        ma = rm * cm(4 + 2 * j)
        q = exp(-ma * ldj)
        do k = 1, 3
          p = exp(cm(4 + 2 * j) * log(lam(k)))
          tau(k) = tau(k) + cm(3 + 2 * j) * (p - q)
        end do
      end do
c     Elastic Cauchy stress in the unrotated frame, sum sigma_k N_k N_k.
      call skin_voigt(tau, dj, v, sn)
c     QLV: h_i = e^(-b dt) h_i + g_i (1 - e^(-b dt)) / (b dt) delta s_e.
      ginf = 1.0d0
      do i = 1, np
        ginf = ginf - cm(12 + 2 * i)
      end do
      do k = 1, 6
        if (cm(34) .gt. 0.5d0) then
          s(k) = ginf * sn(k)
        else
          s(k) = sn(k)
        end if
      end do
      do i = 1, np
        x = cm(13 + 2 * i) * dt1
        decay = exp(-x)
        if (x .gt. 1.0d-8) then
          weight = cm(12 + 2 * i) * (1.0d0 - decay) / x
        else
          weight = cm(12 + 2 * i) * (1.0d0 - 0.5d0 * x)
        end if
        do k = 1, 6
          ih = 6 + 6 * (i - 1) + k
          if (cm(34) .gt. 0.5d0) then
            h = decay * hsv(ih) + weight * (sn(k) - hsv(k))
            s(k) = s(k) + h
            hsv(ih) = h
          end if
        end do
      end do
      do k = 1, 6
        hsv(k) = sn(k)
      end do
c     Damage on the largest principal stretch so far (never heals).
      lamax = max(hsv(6 * np + 7), 1.0d0, lam(1), lam(2), lam(3))
      hsv(6 * np + 7) = lamax
      d = 0.0d0
      x = lamax - cm(32)
      if (cm(35) .gt. 0.5d0 .and. x .gt. 0.0d0) then
        d = min(1.0d0, max(0.0d0, cm(30) * x + cm(31) * x * x))
      end if
      hsv(6 * np + 8) = d
      if (cm(36) .gt. 0.5d0 .and. lamax .ge. cm(33)) failel = .true.
c     sigma = R ((1 - D) s) R^T with R = F U^-1, U^-1 = V diag(1/l) V^T.
      do j = 1, 3
        do i = 1, 3
          u(i, j) = v(i,1) * v(j,1) / lam(1) + v(i,2) * v(j,2) / lam(2)
     &            + v(i,3) * v(j,3) / lam(3)
        end do
      end do
      do j = 1, 3
        do i = 1, 3
          rmat(i, j) = f(i,1) * u(1,j) + f(i,2) * u(2,j)
     &               + f(i,3) * u(3,j)
        end do
      end do
      big = 1.0d0 - d
      do k = 1, 6
        s(k) = big * s(k)
      end do
      call skin_rotate(rmat, s, sig)
      return
      end

c     Cyclic Jacobi eigen-decomposition of the symmetric 3x3 matrix a:
c     eigenvalues w (ascending), eigenvectors the columns of v.
      subroutine skin_jacobi(a, w, v)
      implicit none
      real*8 a(3,3), w(3), v(3,3), b(3,3), off, th, t, cs, sn, tau
      real*8 g, hh, tmp
      integer i, j, k, sweep, p, q
      do j = 1, 3
        do i = 1, 3
          b(i, j) = a(i, j)
          v(i, j) = 0.0d0
        end do
        v(j, j) = 1.0d0
      end do
      do sweep = 1, 50
        off = b(1,2) ** 2 + b(1,3) ** 2 + b(2,3) ** 2
        if (off .le. 1.0d-40 * (b(1,1) ** 2 + b(2,2) ** 2
     &      + b(3,3) ** 2)) exit
        do p = 1, 2
          do q = p + 1, 3
            if (abs(b(p, q)) .gt. 0.0d0) then
              th = (b(q, q) - b(p, p)) / (2.0d0 * b(p, q))
              t = sign(1.0d0, th) / (abs(th) + sqrt(th * th + 1.0d0))
              cs = 1.0d0 / sqrt(t * t + 1.0d0)
              sn = t * cs
              tau = sn / (1.0d0 + cs)
              hh = t * b(p, q)
              b(p, p) = b(p, p) - hh
              b(q, q) = b(q, q) + hh
              b(p, q) = 0.0d0
              b(q, p) = 0.0d0
              do k = 1, 3
                if (k .ne. p .and. k .ne. q) then
                  g = b(k, p)
                  hh = b(k, q)
                  b(k, p) = g - sn * (hh + g * tau)
                  b(p, k) = b(k, p)
                  b(k, q) = hh + sn * (g - hh * tau)
                  b(q, k) = b(k, q)
                end if
              end do
              do k = 1, 3
                g = v(k, p)
                hh = v(k, q)
                v(k, p) = g - sn * (hh + g * tau)
                v(k, q) = hh + sn * (g - hh * tau)
              end do
            end if
          end do
        end do
      end do
      do k = 1, 3
        w(k) = b(k, k)
      end do
c     Ascending order (the largest stretch is the last).
      do i = 1, 2
        do j = i + 1, 3
          if (w(j) .lt. w(i)) then
            tmp = w(i)
            w(i) = w(j)
            w(j) = tmp
            do k = 1, 3
              tmp = v(k, i)
              v(k, i) = v(k, j)
              v(k, j) = tmp
            end do
          end if
        end do
      end do
      return
      end

c     s = sum_k (tau_k / J) N_k N_k^T in dermadyn's Voigt order
c     (xx yy zz yz xz xy), N_k the columns of v.
      subroutine skin_voigt(tau, dj, v, s)
      implicit none
      real*8 tau(3), dj, v(3,3), s(6), c
      integer k
      do k = 1, 6
        s(k) = 0.0d0
      end do
      do k = 1, 3
        c = tau(k) / dj
        s(1) = s(1) + c * v(1,k) * v(1,k)
        s(2) = s(2) + c * v(2,k) * v(2,k)
        s(3) = s(3) + c * v(3,k) * v(3,k)
        s(4) = s(4) + c * v(2,k) * v(3,k)
        s(5) = s(5) + c * v(1,k) * v(3,k)
        s(6) = s(6) + c * v(1,k) * v(2,k)
      end do
      return
      end

c     sig = R s R^T from dermadyn's Voigt s (xx yy zz yz xz xy), written
c     in LS-DYNA's order (xx yy zz xy yz zx).
      subroutine skin_rotate(r, s, sig)
      implicit none
      real*8 r(3,3), s(6), sig(*), a(3,3), b(3,3)
      integer i, j
      a(1,1) = s(1)
      a(2,2) = s(2)
      a(3,3) = s(3)
      a(2,3) = s(4)
      a(3,2) = s(4)
      a(1,3) = s(5)
      a(3,1) = s(5)
      a(1,2) = s(6)
      a(2,1) = s(6)
      do j = 1, 3
        do i = 1, 3
          b(i, j) = r(i,1) * a(1,j) + r(i,2) * a(2,j) + r(i,3) * a(3,j)
        end do
      end do
      do j = 1, 3
        do i = 1, 3
          a(i, j) = b(i,1) * r(j,1) + b(i,2) * r(j,2) + b(i,3) * r(j,3)
        end do
      end do
      sig(1) = a(1,1)
      sig(2) = a(2,2)
      sig(3) = a(3,3)
      sig(4) = a(1,2)
      sig(5) = a(2,3)
      sig(6) = a(3,1)
      return
      end
