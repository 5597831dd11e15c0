"""The equation of every notes item, as LaTeX: the notes' form, and the corrected form where an erratum applies.

One table, in the notes' order, readable beside the notes: ``EQUATIONS[id]`` is an :class:`Equation`. The site
renders both forms as MathML at build time (``docs/hooks.py``) and the catalogue's JSON carries them. Symbols are
the notes' (T̂, N̂, B̂, s', κ_s, ψ_u, L_q, σ°, …); where the notes print a wrong formula, ``notes`` keeps what they
print and ``corrected`` gives what fgraphics computes, with the errata that say why (``docs/errata.md``).
"""

from __future__ import annotations

from dataclasses import dataclass

__all__ = ["EQUATIONS", "Equation"]


@dataclass(frozen=True)
class Equation:
    """The LaTeX of one notes item.

    Parameters
    ----------
    notes : the formula as the notes state it (LaTeX, no surrounding ``$``).
    corrected : the formula fgraphics implements, where an erratum changes it ("" when the notes' form is right).
    errata : ids of the errata in ``docs/errata.md`` that touch the item (its formula, sign, domain or naming).
    """

    notes: str
    corrected: str = ""
    errata: tuple[str, ...] = ()


_T, _N, _B, _U = r"\hat{\mathbf{T}}", r"\hat{\mathbf{N}}", r"\hat{\mathbf{B}}", r"\hat{\mathbf{U}}"

EQUATIONS: dict[str, Equation] = {
    # §1.1 curves
    "def-1.1.1": Equation(r"C = \{\gamma(t) : t \in \mathcal{D}\},\quad \gamma : \mathcal{D} \subseteq \mathbb{R}"
                          r" \rightarrow \mathbb{R}^n"),
    "def-1.1.2": Equation(r"\mathbf{v}(t) = \gamma'(t),\quad \text{speed } s'(t) = \|\gamma'(t)\|"),
    "sec-1.1.1-arc-length": Equation(r"s(t) = \int_a^t \|\gamma'(u)\|\, du,\quad s'(t) = \|\gamma'(t)\|"),
    "def-1.1.3": Equation(_T + r"(t) = \frac{\gamma'(t)}{\|\gamma'(t)\|}"),
    "def-1.1.4": Equation(_N + r"(t) = \frac{" + _T + r"'(t)}{\|" + _T + r"'(t)\|}", errata=("E1.1-5",)),
    "def-1.1.5": Equation(r"\tilde{\gamma}(s) = \gamma(\varphi(s)),\quad \varphi = s^{-1},\quad"
                          r" \|\tilde{\gamma}'(s)\| = 1"),
    "def-1.1.6": Equation(_T + r"'(t) = s'(t)\,\kappa_s(t)\," + _N + r"(t)",
                          corrected=_T + r"'(t) = s'(t)\,\kappa_s(t)\,\hat{\mathbf{N}}_s(t),\quad"
                          r" \hat{\mathbf{N}}_s = (-\hat{T}_y, \hat{T}_x),\quad"
                          r" \kappa_s = \frac{x'y'' - y'x''}{s'^3} = \frac{\phi'(t)}{s'(t)}",
                          errata=("E1.1-1", "E1.1-2", "E1.1-3", "E1.1-4")),
    "def-1.1.7": Equation(_B + r"(t) = " + _T + r"(t) \times " + _N + r"(t)", errata=("E1.1-7",)),
    "def-1.1.8": Equation(_B + r"'(t) = -s'(t)\,\tau(t)\," + _N + r"(t),\quad"
                          r" \tau = \frac{(\gamma' \times \gamma'') \cdot \gamma'''}{\|\gamma' \times \gamma''\|^2}",
                          errata=("E1.1-6", "E1.1-7")),
    "sec-1.1.3-curvature": Equation(r"\kappa(t) = \frac{\|" + _T + r"'(t)\|}{s'(t)}"
                                    r" = \frac{\|\gamma' \times \gamma''\|}{\|\gamma'\|^3}",
                                    corrected=r"\kappa(t) = \frac{\|" + _T + r"'(t)\|}{s'(t)} = \frac{\sqrt{\|\gamma'\|^2"
                                    r" \|\gamma''\|^2 - (\gamma' \cdot \gamma'')^2}}{\|\gamma'\|^3}\quad"
                                    r"(\text{any } n)",
                                    errata=("E1.1-7",)),
    "sec-1.1.3-frenet-serret": Equation(r"\frac{d}{dt}\begin{bmatrix}" + _T + r"\\" + _N + r"\\" + _B
                                        + r"\end{bmatrix} = s'\begin{bmatrix} 0 & \kappa & 0 \\ -\kappa & 0 & \tau"
                                        r" \\ 0 & -\tau & 0 \end{bmatrix}\begin{bmatrix}" + _T + r"\\" + _N + r"\\"
                                        + _B + r"\end{bmatrix}", errata=("E1.1-5",)),
    "sec-1.1.3-frenet-serret-matrix": Equation(r"A = s'\begin{bmatrix} 0 & \kappa & 0 \\ -\kappa & 0 & \tau \\ 0 &"
                                               r" -\tau & 0 \end{bmatrix},\quad A^T = -A"),
    "sec-1.1.3-osculating-circle": Equation(r"\mathbf{c}(t) = \gamma(t) + \frac{1}{\kappa(t)}" + _N
                                            + r"(t),\quad r(t) = \frac{1}{\kappa(t)}"),
    # §1.2 manifolds and the Gauss map
    "def-1.2.1": Equation(r"\emptyset, \mathcal{M} \in \mathcal{O};\quad U, V \in \mathcal{O} \Rightarrow U \cap V"
                          r" \in \mathcal{O};\quad U_\alpha \in \mathcal{O} \Rightarrow \bigcup_\alpha U_\alpha \in"
                          r" \mathcal{O}"),
    "def-1.2.2": Equation(r"\forall \mathbf{p} \in \mathcal{M}\ \exists U \ni \mathbf{p},\ \varphi : U \rightarrow V"
                          r" \subset \mathbb{R}^n \text{ a homeomorphism}"),
    "def-1.2.3": Equation(r"\forall \varphi_\alpha \in \mathcal{A}.\ \varphi_\alpha \in C^k(U, V)"),
    "def-1.2.4": Equation(r"d_{\mathbf{p}}f = \left(\frac{\partial f^i}{\partial x_j}\right)_{m \times n},\quad"
                          r" d_{\mathbf{p}}(g \circ f) = d_{f(\mathbf{p})}g \circ d_{\mathbf{p}}f"),
    "def-1.2.5": Equation(r"T_{\mathbf{p}}\mathcal{M} = d_{\mathbf{0}}\psi(\mathbb{R}^n) \subset \mathbb{R}^m,\quad"
                          r" \varphi(\mathbf{p}) = \mathbf{0}"),
    "def-1.2.6": Equation(r"d_{\mathbf{p}}f = d_{\mathbf{0}}\tilde{\psi} \circ d_{\mathbf{0}}f' \circ"
                          r" (d_{\mathbf{0}}\psi)^{-1},\quad f' = \tilde{\varphi} \circ f \circ \psi",
                          errata=("E1.2-2",)),
    "def-1.2.7": Equation(_N + r"(\mathbf{p}) = \frac{\psi_u \times \psi_v}{\|\psi_u \times \psi_v\|},\quad"
                          r" " + _N + r" : U \rightarrow \mathcal{S}^3",
                          corrected=_N + r"(\mathbf{p}) = \frac{\psi_u \times \psi_v}{\|\psi_u \times \psi_v\|},"
                          r"\quad " + _N + r" : U \rightarrow \mathcal{S}^2",
                          errata=("E1.2-1",)),
    "thm-1.2.1": Equation(r"d_0\psi = d_0\tilde{\psi} \circ d_0\xi,\ \xi = \tilde{\varphi} \circ \psi\quad"
                          r"\Rightarrow\quad d_0\psi(\mathbb{R}^n) = d_0\tilde{\psi}(\mathbb{R}^n)"),
    "thm-1.2.2": Equation(r"T_{\mathbf{p}}\mathcal{M} = \operatorname{span}\left\{\left(\frac{\partial \psi}"
                          r"{\partial x_1}\right)_{\mathbf{0}}, \dots, \left(\frac{\partial \psi}{\partial x_n}"
                          r"\right)_{\mathbf{0}}\right\}"),
    # §1.3 fundamental forms
    "def-1.3.1": Equation(r"I_{\mathbf{p}}(\mathbf{x}) = \mathbf{x}^T \begin{bmatrix} E & F \\ F & G \end{bmatrix}"
                          r"\mathbf{x},\quad E = \psi_u \cdot \psi_u,\ F = \psi_u \cdot \psi_v,\ G = \psi_v \cdot"
                          r" \psi_v"),
    "sec-1.3-area-element": Equation(r"dA = \sqrt{EG - F^2}\, du\, dv = \|\psi_u \times \psi_v\|\, du\, dv"),
    "def-1.3.2": Equation(r"II_{\mathbf{p}}(\mathbf{x}) = -I_{\mathbf{p}}(d_{\mathbf{p}}" + _N + r"(\mathbf{x}),"
                          r" \mathbf{x}) = \mathbf{x}^T \begin{bmatrix} e & f \\ f & g \end{bmatrix}\mathbf{x},"
                          r"\quad e = \psi_{uu} \cdot " + _N + r",\ f = \psi_{uv} \cdot " + _N + r",\ g = \psi_{vv}"
                          r" \cdot " + _N, errata=("E1.3-1",)),
    "sec-1.3-shape-operator": Equation(r"d_{\mathbf{p}}" + _N + r" : T_{\mathbf{p}}\mathcal{M} \rightarrow"
                                       r" T_{" + _N + r"(\mathbf{p})}\mathcal{S}^3",
                                       corrected=r"d_{\mathbf{p}}" + _N + r" = -\mathrm{I}^{-1}\mathrm{II},\quad"
                                       r" S = -d_{\mathbf{p}}" + _N + r" = \begin{bmatrix} E & F \\ F & G"
                                       r" \end{bmatrix}^{-1}\begin{bmatrix} e & f \\ f & g \end{bmatrix}",
                                       errata=("E1.2-3",)),
    # §1.4 curvature
    "def-1.4.1": Equation(r"\kappa_n(t) = \frac{1}{s'(t)}\, " + _T + r"'(t) \cdot " + _N + r"(t)"),
    "thm-1.4.1": Equation(r"\kappa_n = II_{\mathbf{p}}(\hat{\mathbf{x}}) = \frac{II_{\mathbf{p}}(\mathbf{x})}"
                          r"{I_{\mathbf{p}}(\mathbf{x})} = \frac{e x_1^2 + 2 f x_1 x_2 + g x_2^2}{E x_1^2 + 2 F x_1"
                          r" x_2 + G x_2^2}"),
    "def-1.4.2": Equation(r"d_{\mathbf{p}}" + _N + r"(\mathbf{e}_i) = -\kappa_i \mathbf{e}_i,\quad"
                          r" \text{eigenvectors of } II",
                          corrected=r"\begin{bmatrix} e & f \\ f & g \end{bmatrix}\mathbf{x}_i = \kappa_i"
                          r" \begin{bmatrix} E & F \\ F & G \end{bmatrix}\mathbf{x}_i,\quad \kappa_1 \geq \kappa_2",
                          errata=("E1.4-1",)),
    "thm-1.4.2": Equation(r"\kappa_n(\theta) = \kappa_1 \cos^2\theta + \kappa_2 \sin^2\theta"),
    "def-1.4.3": Equation(r"K = \kappa_1 \kappa_2 = \frac{eg - f^2}{EG - F^2},\quad H = \frac{\kappa_1 + \kappa_2}"
                          r"{2}"),
    "sec-1.4.3-mean-curvature": Equation(r"H = -\frac{1}{2}\operatorname{tr}(d_{\mathbf{p}}" + _N + r") ="
                                         r" \frac{1}{2\pi}\int_0^{2\pi} \kappa_n(\theta)\, d\theta = \frac{eG - 2fF"
                                         r" + gE}{2(EG - F^2)}"),
    "sec-1.4.3-brioschi": Equation(r"K = \frac{\det\begin{bmatrix} -\frac{1}{2}E_{vv} + F_{uv} - \frac{1}{2}G_{uu}"
                                   r" & \frac{1}{2}E_u & F_u - \frac{1}{2}E_v \\ F_v - \frac{1}{2}G_u & E & F \\"
                                   r" \frac{1}{2}G_v & F & G \end{bmatrix} - \det\begin{bmatrix} 0 & \frac{1}{2}E_v"
                                   r" & \frac{1}{2}G_u \\ \frac{1}{2}E_v & E & F \\ \frac{1}{2}G_u & F & G"
                                   r" \end{bmatrix}}{(EG - F^2)^2}"),
    # §1.5 geodesics
    "def-1.5.1": Equation(r"\{" + _T + ", " + _U + ", " + _N + r"\},\quad " + _U + " = " + _N + r" \times " + _T,
                          errata=("Naming-fernet",)),
    "def-1.5.2": Equation(r"\kappa_g(t) = \frac{1}{s'(t)}\left[" + _T + r"'(t), " + _N + r"(t), " + _T
                          + r"(t)\right] = \frac{1}{s'}\, " + _T + r"' \cdot " + _U, errata=("E1.5-2",)),
    "def-1.5.3": Equation(_U + r"'(t) \cdot " + _N + r"(t) = s'(t)\,\tau_g(t)", errata=("E1.5-3",)),
    "def-1.5.4": Equation(r"\kappa_g(t) = 0 \quad \forall t \in \mathcal{D}"),
    "sec-1.5.2-christoffel-symbols": Equation(r"\psi_{ij} = \Gamma^u_{ij}\psi_u + \Gamma^v_{ij}\psi_v + L_{ij}" + _N
                                              + r",\quad \Gamma^k_{ij} = \frac{1}{2} g^{kl}(\partial_i g_{jl} +"
                                              r" \partial_j g_{il} - \partial_l g_{ij})"),
    "thm-1.5.1": Equation(r"\ddot{x}^k + \Gamma^k_{ij}\dot{x}^i \dot{x}^j = 0",
                          corrected=r"\ddot{x}^k + \Gamma^k_{ij}\dot{x}^i \dot{x}^j = 0\quad"
                          r"(\text{locally shortest})",
                          errata=("E1.5-1",)),
    # §1.6 the Laplacian
    "def-1.6.1": Equation(r"\nabla f = \operatorname{div} \nabla f = \sum_i \frac{\partial^2 f}{\partial x_i^2},"
                          r"\quad \Delta_{\mathcal{M}} f = \operatorname{div}_{\mathcal{M}} \nabla_{\mathcal{M}} f",
                          corrected=r"\Delta_{\mathcal{M}} f = \frac{1}{\sqrt{|g|}}\partial_i\left(\sqrt{|g|}\,"
                          r" g^{ij}\partial_j f\right)",
                          errata=("E1.6-5",)),
    "thm-1.6.1": Equation(r"\Delta_{\mathcal{M}} \mathbf{x} = -2H" + _N,
                          corrected=r"\Delta_{\mathcal{M}} \mathbf{x} = 2H" + _N + r"\quad (\kappa_n = " + _T
                          + r"' \cdot " + _N + r" / s')",
                          errata=("E1.6-1",)),
    "sec-1.6.1-uniform-laplacian": Equation(r"L_u f(v_i) = \frac{1}{|\mathcal{N}(v_i)|}\sum_{v_j \in"
                                            r" \mathcal{N}(v_i)} (f(v_j) - f(v_i))",
                                            errata=("E1.6-2",)),
    "sec-1.6.1-cotangent-laplacian": Equation(r"L_c f(v_i) = \frac{1}{2A(v_i)}\sum_{v_j \in \mathcal{N}(v_i)}"
                                              r" (\cot \alpha_{ij} + \cot \beta_{ij})(f(v_j) - f(v_i)),\quad"
                                              r" L_c = M^{-1}C",
                                              errata=("E1.6-2", "E1.6-6")),
    "sec-1.6.1-mass-matrix": Equation(r"A(v_i) = \frac{1}{8}\sum_{v_j \in \mathcal{N}(v_i)} (\cot \alpha_{ij} +"
                                      r" \cot \beta_{ij})\|\mathbf{p}_i - \mathbf{p}_j\|^2",
                                      corrected=r"A_{\text{mixed}}(v_i) = \sum_{f \ni v_i}\begin{cases}"
                                      r" \frac{1}{8}\sum (\cot \alpha + \cot \beta)\|\mathbf{p}_i - \mathbf{p}_j\|^2"
                                      r" & f \text{ not obtuse} \\ \frac{1}{2}A_f & \text{obtuse at } v_i \\"
                                      r" \frac{1}{4}A_f & \text{obtuse elsewhere} \end{cases}",
                                      errata=("E1.6-4",)),
    "sec-1.6.1-discrete-curvature": Equation(r"K(v_i) = \frac{1}{A(v_i)}\left(2\pi - \sum_j \theta_j\right)",
                                             corrected=r"K(v_i) A(v_i) = \begin{cases} 2\pi - \sum_j \theta_j &"
                                             r" v_i \text{ interior} \\ \pi - \sum_j \theta_j & v_i \text{ on the"
                                             r" boundary} \end{cases}",
                                             errata=("E1.6-3",)),
    "sec-1.6.1-mean-curvature-normal": Equation(r"\|H\| = \frac{1}{2}\|L_u \mathbf{x}\| = \frac{1}{2}\|L_c"
                                                r" \mathbf{x}\|",
                                                corrected=r"M^{-1}C\mathbf{x} = 2H" + _N + r",\quad |H| ="
                                                r" \frac{1}{2}\|M^{-1}C\mathbf{x}\|",
                                                errata=("E1.6-1", "E1.6-2")),
    "sec-1.6.1-vertex-normals": Equation(r"\hat{\mathbf{n}}_f = \frac{(\mathbf{p}_j - \mathbf{p}_i) \times"
                                         r" (\mathbf{p}_k - \mathbf{p}_i)}{\|(\mathbf{p}_j - \mathbf{p}_i) \times"
                                         r" (\mathbf{p}_k - \mathbf{p}_i)\|},\quad \hat{\mathbf{n}}_v = \frac{\sum_{f"
                                         r" \ni v} w_f \hat{\mathbf{n}}_f}{\|\sum_{f \ni v} w_f \hat{\mathbf{n}}_f\|}"),
    # §2.1 representations
    "def-2.1.1": Equation(r"S = \{\mathbf{x} : f(\mathbf{x}) = 0\},\quad \mathbf{n} = \nabla f(\mathbf{p}),\quad"
                          r" K = \frac{\nabla f^T \operatorname{adj}(\nabla^2 f)\nabla f}{\|\nabla f\|^4}",
                          errata=("E2.1-1",)),
    "sec-2.1.1-implicit-mean-curvature": Equation(r"H = \frac{\nabla f \, \nabla^2 f \, \nabla f^T - \|\nabla f\|^2"
                                                  r" \operatorname{tr} \nabla^2 f}{2\|\nabla f\|^3}"),
    "def-2.1.2": Equation(r"C = \{\gamma(t) : t \in \mathcal{D}\},\quad t^* = \operatorname{argmin}_{t \in \mathcal{D}}"
                          r" \|\gamma(t) - \mathbf{x}\|"),
    "def-2.1.3": Equation(r"e \in E \text{ non-manifold} \iff |\{f \in \mathcal{F} : e \subset f\}| > 2"),
    "sec-2.1.3-non-manifold-vertices": Equation(r"v \text{ non-manifold} \iff \text{the faces at } v"
                                                r" \text{ form more than one fan}"),
    "sec-2.1.3-euler-characteristic": Equation(r"\chi = |V| - |E| + |\mathcal{F}| = 2 - 2g"),
    "sec-2.1.3-self-intersections": Equation(r"f_a \cap f_b \neq \emptyset,\quad f_a, f_b \in \mathcal{F}"
                                             r" \text{ sharing no vertex}"),
    "def-2.1.4": Equation(r"S_P = \{\mathbf{x} : F(\mathbf{x}) = \mathbf{x}\},\quad F(\mathbf{r}) ="
                          r" F(F(\mathbf{r}))"),
    "sec-2.1.4-mls-projection": Equation(r"\min_{\mathbf{a}, \hat{\mathbf{n}}} \sum_{i=1}^N ((\mathbf{p}_i -"
                                         r" \mathbf{a}) \cdot \hat{\mathbf{n}})^2\, \theta(\|\mathbf{p}_i -"
                                         r" \mathbf{a}\|),\quad \min_g \sum_{i=1}^N (g(x_i, y_i) - z_i)^2\,"
                                         r" \theta(\|\mathbf{p}_i - \mathbf{a}\|),\quad \mathbf{r}' = \mathbf{a} +"
                                         r" g(0, 0)\hat{\mathbf{n}}"),
    # §2.2 registration
    "def-2.2.1": Equation(r"d_g(P, Q) = \sum_{\mathbf{p}_i \in P}\sum_{\mathbf{q}_i \in Q} g(\mathbf{p}_i,"
                          r" \mathbf{q}_i)",
                          corrected=r"E(\mathbf{T}) = \sum_i w_i \|\mathbf{T}(\mathbf{p}_i) - \mathbf{q}_i\|^2",
                          errata=("E2.2-4", "E2.2-3")),
    "thm-2.2.1": Equation(r"\mathbf{T}(\mathbf{x}) = L_q(\mathbf{x}) + L_q(\bar{\mathbf{p}}) - \bar{\mathbf{q}},"
                          r"\quad q = \mathbf{v}_1(\Lambda)",
                          corrected=r"\mathbf{T}(\mathbf{x}) = L_q(\mathbf{x} - \bar{\mathbf{p}}) +"
                          r" \bar{\mathbf{q}},\quad q = \operatorname{argmax}_{|q| = 1} q^T \Lambda q,\quad \bar{\mathbf{p}} ="
                          r" \frac{\sum_i w_i \mathbf{p}_i}{\sum_i w_i}",
                          errata=("E2.2-1", "E2.2-2", "E2.2-3")),
    "sec-2.2.1-icp": Equation(r"\mathbf{T}_{k+1} = \operatorname{argmin}_{\mathbf{T}} \sum_i w_i \|\mathbf{T}(\mathbf{p}_i) -"
                              r" \mathbf{q}_{c_k(i)}\|^2,\quad c_k(i) = \operatorname{argmin}_j \|\mathbf{T}_k(\mathbf{p}_i) -"
                              r" \mathbf{q}_j\|",
                              errata=("E2.2-1", "E2.2-2", "E2.2-3", "E2.2-4")),
    # §3 animation and deformation
    "def-3.0.1": Equation(r"\mathbf{p}(t) = f(\mathbf{q}(t)),\quad t = 0, 1, \dots, \text{FRAMES} - 1"),
    "sec-3.1-free-form-deformation": Equation(r"\mathbf{x}' = \sum_{i=0}^{l}\sum_{j=0}^{m}\sum_{k=0}^{n}"
                                              r" B_i^l(s) B_j^m(t) B_k^n(u)\, \mathbf{P}_{ijk},\quad B_i^l(s) ="
                                              r" \binom{l}{i} s^i (1 - s)^{l - i}"),
    "sec-3.1-cage-deformation": Equation(r"\mathbf{x}' = \sum_i \lambda_i(\mathbf{x})\mathbf{c}'_i,\quad \lambda_i"
                                         r" = \frac{w_i}{\sum_j w_j},\quad w_i = \frac{\tan(\alpha_{i-1}/2) +"
                                         r" \tan(\alpha_i/2)}{\|\mathbf{c}_i - \mathbf{x}\|}"),
    "sec-3.1-cage-deformation-3d": Equation(r"\mathbf{x}' = \sum_j \lambda_j(\mathbf{x})\mathbf{c}'_j,\quad"
                                            r" \lambda_j = \frac{w_j}{\sum_k w_k},\quad w_j(\mathbf{x}) ="
                                            r" \int_{\mathcal{S}^2} \frac{\phi_j(\mathbf{y}(\omega))}{\|\mathbf{y}"
                                            r"(\omega) - \mathbf{x}\|}\, d\omega"),
    "sec-3.1-mass-spring": Equation(r"m_i \ddot{\mathbf{x}}_i = \sum_{j} \left(-k_{ij}(\|\mathbf{x}_i -"
                                    r" \mathbf{x}_j\| - l_{ij})\hat{\mathbf{d}}_{ij} - c_{ij}((\dot{\mathbf{x}}_i -"
                                    r" \dot{\mathbf{x}}_j) \cdot \hat{\mathbf{d}}_{ij})\hat{\mathbf{d}}_{ij}\right)"
                                    r" + \mathbf{f}_i"),
    "def-3.1.1": Equation(r"\mathbf{T}(\mathbf{x}) = \mathbf{R}(\mathbf{x}) + \mathbf{t},\quad \mathbf{R}^T"
                          r"\mathbf{R} = I",
                          corrected=r"\mathbf{T}(\mathbf{x}) = \mathbf{R}\mathbf{x} + \mathbf{t},\quad"
                          r" \mathbf{R}^T\mathbf{R} = I,\ \det \mathbf{R} = +1",
                          errata=("E3.1-1",)),
    "def-3.2.1": Equation(r"\gamma(u) = h_{00}(u)\mathbf{q}_i + h_{10}(u)\mathbf{m}_i + h_{01}(u)\mathbf{q}_{i+1}"
                          r" + h_{11}(u)\mathbf{m}_{i+1},\quad \mathbf{m}_i = \frac{\mathbf{q}_{i+1} -"
                          r" \mathbf{q}_{i-1}}{2},\quad \gamma \in C^1"),
    "sec-3.2-bezier-curves": Equation(r"\gamma(t) = \sum_{i=0}^{n} \binom{n}{i} t^i (1 - t)^{n - i}"
                                      r" \mathbf{P}_i"),
    "sec-3.2-keyframed-rotations": Equation(r"q(t) = \operatorname{slerp}(\tau; q_i, q_{i+1}),\quad \tau ="
                                            r" \frac{t - t_i}{t_{i+1} - t_i}"),
    "def-3.2.2": Equation(r"\mathbf{p}' = \left(\sum_{i=1}^n w_i \mathbf{T}_i\right)\mathbf{p},\quad w_i \geq 0,"
                          r"\ \sum_i w_i = 1,\quad \mathbf{T}_i = \mathbf{W}_i \mathbf{B}_i^{-1}"),
    # §3.3 quaternions
    "def-3.3.1": Equation(r"pq = p_0 q_0 - \mathbf{p} \cdot \mathbf{q} + p_0 \mathbf{q} + q_0 \mathbf{p} +"
                          r" \mathbf{p} \times \mathbf{q},\quad \hat{\mathbf{i}}^2 = \hat{\mathbf{j}}^2 ="
                          r" \hat{\mathbf{k}}^2 = \hat{\mathbf{i}}\hat{\mathbf{j}}\hat{\mathbf{k}} = -1"),
    "sec-3.3.2-composition": Equation(r"L_q(L_p(\mathbf{v})) = L_{qp}(\mathbf{v})"),
    "def-3.3.2": Equation(r"q^* = q_0 - \mathbf{q}"),
    "def-3.3.3": Equation(r"|q| = \sqrt{q^* q} = \sqrt{q_0^2 + q_1^2 + q_2^2 + q_3^2}"),
    "def-3.3.4": Equation(r"q^{-1} = \frac{q^*}{|q|^2}"),
    "sec-3.3.2-unit-inverse": Equation(r"|\hat{q}| = 1 \Rightarrow \hat{q}^{-1} = \hat{q}^*,\quad L_{\hat{q}^*} ="
                                       r" L_{\hat{q}}^{-1}"),
    "def-3.3.5": Equation(r"L_q(\mathbf{v}) = q \mathbf{v} q^* = (q_0^2 - \|\mathbf{q}\|^2)\mathbf{v} +"
                          r" 2(\mathbf{q} \cdot \mathbf{v})\mathbf{q} + 2q_0(\mathbf{q} \times \mathbf{v})"),
    "sec-3.3.2-rotation-matrix": Equation(r"R(q) = \begin{bmatrix} 1 - 2(q_2^2 + q_3^2) & 2(q_1 q_2 - q_0 q_3) &"
                                          r" 2(q_1 q_3 + q_0 q_2) \\ 2(q_1 q_2 + q_0 q_3) & 1 - 2(q_1^2 + q_3^2) &"
                                          r" 2(q_2 q_3 - q_0 q_1) \\ 2(q_1 q_3 - q_0 q_2) & 2(q_2 q_3 + q_0 q_1) & 1"
                                          r" - 2(q_1^2 + q_2^2) \end{bmatrix}"),
    "sec-3.3.2-quaternion-from-matrix": Equation(r"q_0 = \frac{1}{2}\sqrt{1 + \operatorname{tr} R},\quad"
                                                 r" \mathbf{q} = \frac{1}{4q_0}\begin{bmatrix} R_{32} - R_{23} \\"
                                                 r" R_{13} - R_{31} \\ R_{21} - R_{12} \end{bmatrix},\quad q_0 \geq"
                                                 r" 0"),
    "thm-3.3.1": Equation(r"q = \cos\frac{\theta}{2} + \hat{\mathbf{u}}\sin\frac{\theta}{2}\ \Rightarrow"
                          r"\  L_q(\mathbf{v}) = \cos\theta\, \mathbf{v} + (1 - \cos\theta)(\hat{\mathbf{u}} \cdot"
                          r" \mathbf{v})\hat{\mathbf{u}} + \sin\theta\, \hat{\mathbf{u}} \times \mathbf{v}",
                          errata=("E3.3-1",)),
    "sec-3.3.3-rotation-vector": Equation(r"\theta\hat{\mathbf{u}} = 2\ln q,\quad \theta = 2\operatorname{atan2}"
                                          r"(\|\mathbf{q}\|, q_0)"),
    "def-3.3.6": Equation(r"e^q = \sum_{k=0}^{\infty} \frac{q^k}{k!}"),
    "thm-3.3.2": Equation(r"e^q = e^{q_0}\left(\cos\theta + \hat{\mathbf{u}}\sin\theta\right),\quad \mathbf{q} ="
                          r" \theta\hat{\mathbf{u}}"),
    "sec-3.3.3-logarithm": Equation(r"\ln q = \ln|q|(\cos\theta + \hat{\mathbf{u}}\sin\theta) = \ln|q| + \ln"
                                    r" e^{\hat{\mathbf{u}}\theta}",
                                    corrected=r"\ln q = \ln|q| + \hat{\mathbf{u}}\theta,\quad \theta ="
                                    r" \operatorname{atan2}(\|\mathbf{q}\|, q_0)",
                                    errata=("E3.3-2",)),
    "def-3.3.7": Equation(r"q^\rho = |q|^\rho\left(\cos\rho\theta + \hat{\mathbf{u}}\sin\rho\theta\right)"),
    # §3.4 dual numbers and dual quaternions
    "def-3.4.1": Equation(r"\bar{d} = a + \epsilon b,\ \epsilon^2 = 0,\quad (a_1 + \epsilon b_1)(a_2 + \epsilon"
                          r" b_2) = a_1 a_2 + \epsilon(a_1 b_2 + b_1 a_2)"),
    "def-3.4.2": Equation(r"\bar{d}^{-1} = \frac{1}{a}\left(1 - \epsilon\frac{b}{a}\right),\quad a \neq 0"),
    "sec-3.4.1-dual-functions": Equation(r"f(a + \epsilon b) = f(a) + \epsilon b\frac{f''(a)}{1!} + \epsilon^2"
                                         r" b^2\frac{f''(a)}{2!} + \dots",
                                         corrected=r"f(a + \epsilon b) = f(a) + \epsilon b f'(a)",
                                         errata=("E3.4-1",)),
    "def-3.4.3": Equation(r"\sigma = p + \epsilon q,\quad \sigma_1 \otimes \sigma_2 = p_1 p_2 + \epsilon(p_1 q_2 +"
                          r" q_1 p_2)"),
    "def-3.4.4": Equation(r"\sigma^\bullet = p - \epsilon q"),
    "def-3.4.5": Equation(r"\sigma^* = p^* + \epsilon q^*"),
    "def-3.4.6": Equation(r"\sigma^\circ = (\sigma^*)^\bullet = p^* - \epsilon q^*"),
    "def-3.4.7": Equation(r"\sigma \times \sigma^* = 1",
                          corrected=r"\sigma \otimes \sigma^* = 1 \iff |p| = 1,\ p_0 q_0 + \mathbf{p} \cdot"
                          r" \mathbf{q} = 0,\quad \|\sigma\| = \sqrt{\sigma \otimes \sigma^*} = |p| + \epsilon"
                          r"\frac{p_0 q_0 + \mathbf{p} \cdot \mathbf{q}}{|p|}",
                          errata=("E3.4-3",)),
    "sec-3.4.2-inverse": Equation(r"\sigma^{-1} = p^{-1}(1 - \epsilon q p^{-1}),\quad p \neq 0"),
    "def-3.4.8": Equation(r"L_\sigma(\mathbf{v}) = \mathfrak{D}^{-1}(\sigma \otimes \mathfrak{D}(\mathbf{v})"
                          r" \otimes \sigma^\circ),\quad \mathfrak{D}(\mathbf{v}) = 1 + \epsilon\mathbf{v}"),
    "thm-3.4.1": Equation(r"\sigma = r + \frac{\epsilon}{2}\mathbf{t}r\ \Rightarrow\ L_\sigma(\mathbf{v}) ="
                          r" L_r(\mathbf{v}) + \mathbf{t}"),
    "sec-3.4.3-homogeneous-matrix": Equation(r"\mathbf{T}(\sigma) = \begin{bmatrix} R(r) & \mathbf{t} \\"
                                             r" \mathbf{0}^T & 1 \end{bmatrix},\quad \mathbf{t} = 2\, q r^*"),
    "def-3.4.9": Equation(r"(\hat{\mathbf{l}}, \mathbf{m}),\quad \mathbf{m} = \mathbf{p} \times \hat{\mathbf{l}},"
                          r"\quad \mathbf{p}_\perp = \hat{\mathbf{l}} \times \mathbf{m}"),
    "thm-3.4.2": Equation(r"\hat{\mathbf{l}} = \hat{\mathbf{u}},\quad \mathbf{m} = \frac{1}{2}\left(\mathbf{t}"
                          r" \times \hat{\mathbf{l}} - \hat{\mathbf{l}} \times (\hat{\mathbf{l}} \times \mathbf{t})"
                          r"\cot\frac{\theta}{2}\right),\quad d = \mathbf{t} \cdot \hat{\mathbf{l}}",
                          errata=("E3.4-2", "Naming-pitch")),
    "thm-3.4.3": Equation(r"\sigma = \cos\frac{\bar{\theta}}{2} + \sin\frac{\bar{\theta}}{2}\, l,\quad"
                          r" \bar{\theta} = \theta + \epsilon d,\ l = \hat{\mathbf{l}} + \epsilon\mathbf{m}",
                          errata=("E3.4-2",)),
    "def-3.4.10": Equation(r"e^\sigma = \sum_{k=0}^{\infty} \frac{\sigma^k}{k!}"),
    "thm-3.4.4": Equation(r"e^{\frac{\bar{\theta}}{2} l} = \cos\frac{\bar{\theta}}{2} +"
                          r" \sin\frac{\bar{\theta}}{2}\, l"),
    "sec-3.4.5-logarithm": Equation(r"\ln\sigma = \frac{\bar{\theta}}{2}\, l"),
    "def-3.4.11": Equation(r"\sigma^\rho = \cos\frac{\rho\bar{\theta}}{2} + \sin\frac{\rho\bar{\theta}}{2}\, l,"
                           r"\quad \rho \in \mathbb{R}"),
    # §3.5 blending
    "sec-3.5.1-matrix-blending": Equation(r"\mathbf{T} = \sum_{i=1}^n w_i \mathbf{T}_i"),
    "sec-3.5.1-linear-blend-skinning": Equation(r"\mathbf{p}' = \sum_{i=1}^n w_i \mathbf{T}_i\mathbf{p}"),
    "sec-3.5.2-naive-interpolation": Equation(r"\theta(\tau) = (1 - \tau)\theta_1 + \tau\theta_2,\quad"
                                              r" \hat{\mathbf{u}}(\tau) = \frac{\sin((1 - \tau)\phi)}{\sin\phi}"
                                              r"\hat{\mathbf{u}}_1 + \frac{\sin(\tau\phi)}{\sin\phi}"
                                              r"\hat{\mathbf{u}}_2", errata=("E3.5-3",)),
    "sec-3.5.2-slerp": Equation(r"\operatorname{slerp}(\tau; q_1, q_2) = \frac{\sin((1 - \tau)\phi)}{\sin\phi}q_1"
                                r" + \frac{\sin(\tau\phi)}{\sin\phi}q_2 = q_1(q_1^* q_2)^\tau,\quad \cos\phi = q_1"
                                r" \cdot q_2"),
    "sec-3.5.2-qlb": Equation(r"\operatorname{QLB}(\mathbf{w}; r_1, \dots, r_n) = \sum_i w_i r_i",
                              corrected=r"\operatorname{QLB}(\mathbf{w}; r_1, \dots, r_n) = \frac{\sum_i w_i r_i}"
                              r"{|\sum_i w_i r_i|}",
                              errata=("E3.5-1",)),
    "sec-3.5.3-sclerp": Equation(r"\operatorname{ScLERP}(\tau; \sigma_1, \sigma_2) = \sigma_1(\sigma_1^{-1}"
                                 r"\sigma_2)^\tau", errata=("E3.5-4",)),
    "sec-3.5.3-dlb": Equation(r"\operatorname{DLB}(\tau; \sigma_1, \sigma_2) = \frac{(1 - \tau)\sigma_1 +"
                              r" \tau\sigma_2}{|(1 - \tau)\sigma_1 + \tau\sigma_2|}",
                              corrected=r"\operatorname{DLB}(\mathbf{w}; \sigma_1, \dots, \sigma_n) = \frac{\sum_i"
                              r" w_i\sigma_i}{\|\sum_i w_i\sigma_i\|},\quad \|\sigma\| = |p| + \epsilon\frac{p \cdot"
                              r" q}{|p|}",
                              errata=("E3.5-2",)),
    "sec-3.5.3-dual-quaternion-skinning": Equation(r"\mathbf{p}' = L_{\hat{\sigma}}(\mathbf{p}),\quad"
                                                   r" \hat{\sigma} = \frac{\sum_i w_i\sigma_i}{\|\sum_i"
                                                   r" w_i\sigma_i\|}", errata=("E3.5-2",)),
    # §4.1 radiometry
    "sec-4.1.1-photon-energy": Equation(r"q = hf = \frac{hc}{\lambda}"),
    "def-4.1.1": Equation(r"Q_\lambda = \frac{\partial Q}{\partial\lambda},\quad Q[\lambda_0, \lambda_1] ="
                          r" \int_{\lambda_0}^{\lambda_1} Q_\lambda\, d\lambda"),
    "def-4.1.2": Equation(r"\Phi = \frac{\partial Q}{\partial t},\quad \Phi = \int \Phi_\lambda\, d\lambda"),
    "def-4.1.3": Equation(r"I = \frac{\partial\Phi}{\partial\Omega},\quad H = \frac{I\cos\theta}{d^2}"),
    "def-4.1.4": Equation(r"L = \frac{\partial^2\Phi}{\partial\Omega\, \partial A\cos\theta},\quad L_\lambda ="
                          r" \frac{\partial^2 I_\lambda}{\partial\Omega\, \partial A\cos\theta},\quad H = \int_\Omega"
                          r" L\cos\theta\, d\omega",
                          corrected=r"L = \frac{\partial^2\Phi}{\partial\Omega\, \partial A\cos\theta},\quad"
                          r" L_\lambda = \frac{\partial I_\lambda}{\partial A\cos\theta},\quad H = \int_\Omega"
                          r" L\cos\theta\, d\omega",
                          errata=("E4.1-2",)),
    "sec-4.1.1-sphere-irradiance": Equation(r"H = \pi L\left(\frac{r}{d}\right)^2"),
    "sec-4.1.3-polygon-irradiance": Equation(r"H(\mathbf{x}) = \int_A L\, \frac{\cos\theta\cos\theta_s}"
                                             r"{\|\mathbf{x} - \mathbf{y}\|^2}\, dA(\mathbf{y})"),
    "def-4.1.5": Equation(r"L_s = \frac{\partial E}{\partial\Omega\cos\theta},\quad E = \int_\Omega L_s\cos\theta"
                          r"\, d\omega = \pi L_s"),
    "def-4.1.6": Equation(r"f_r(\omega_i, \omega_r) = \frac{dL_r(\omega_r)}{L_f(\omega_i)\cos\theta_i\,"
                          r" d\omega_i},\quad f_r = \frac{\rho}{\pi},\quad f_r = \rho(R(\omega_i) \cdot"
                          r" \omega_r)^n", errata=("E4.1-3",)),
    "sec-4.1.2-mirror-brdf": Equation(r"f_r(\mathbf{x}, \omega_i, \omega_r) = \rho\,\delta(\omega_i - \omega_r)",
                                      corrected=r"f_r(\mathbf{x}, \omega_i, \omega_r) = \rho\,\frac{\delta(\omega_r"
                                      r" - R(\omega_i))}{\cos\theta_i},\quad R(\omega) = 2(\hat{\mathbf{n}} \cdot"
                                      r" \omega)\hat{\mathbf{n}} - \omega",
                                      errata=("E4.1-1",)),
    "sec-4.1.3-area-sampling": Equation(r"d\omega = \frac{\cos\theta_s}{\|\mathbf{x} - \mathbf{y}\|^2}\, dA,\quad"
                                        r" p_A = \frac{1}{A}"),
    "sec-4.1.3-rendering-equation": Equation(r"L_r(\mathbf{x}, \omega_r) = \int_A f_r\, L_e(\mathbf{y}, -\omega_i)"
                                             r" G(\mathbf{x}, \mathbf{y})\, dA(\mathbf{y}),\quad G ="
                                             r" \frac{\cos\theta_i\cos\theta_s}{\|\mathbf{x} - \mathbf{y}\|^2}"
                                             r" V(\mathbf{x}, \mathbf{y})"),
    # §4.2 Monte Carlo rendering
    "sec-4.2.1-hemisphere-sampling": Equation(r"p(\omega) = \frac{1}{2\pi},\quad p(\omega) ="
                                              r" \frac{\cos\theta}{\pi}"),
    "sec-4.2.1-uniform-hemisphere-sampling": Equation(r"\omega = W(\xi),\ \xi \sim U[0, 1)^2,\quad p(\omega) ="
                                                      r" \frac{1}{2\pi} \text{ on } \Omega = \{\omega :"
                                                      r" \omega_z \geq 0\}"),
    "sec-4.2.1-sphere-sampling": Equation(r"\omega = W(\xi),\ \xi \sim U[0, 1)^2,\quad p(\omega) ="
                                          r" \frac{1}{4\pi} \text{ on } \mathcal{S}^2"),
    "def-4.2.1": Equation(r"L_s(\mathbf{x}, \omega_r) = L_e(\mathbf{x}, \omega_r) + \int_\Omega f_r(\mathbf{x},"
                          r" \omega_i, \omega_r)\, L_e(\mathbf{r}(\mathbf{x}, \omega_i), -\omega_i)\, d\omega_i",
                          corrected=r"L_s(\mathbf{x}, \omega_r) = L_e(\mathbf{x}, \omega_r) + \int_\Omega"
                          r" f_r(\mathbf{x}, \omega_i, \omega_r)\, L_e(\mathbf{r}(\mathbf{x}, \omega_i), -\omega_i)"
                          r"\cos\theta_i\, d\omega_i",
                          errata=("E4.2-1",)),
    "def-4.2.2": Equation(r"L_s(\mathbf{x}, \omega_r) = L_e(\mathbf{x}, \omega_r) + \int_\Omega f_r(\mathbf{x},"
                          r" \omega_i, \omega_r)\, L_s(\mathbf{r}(\mathbf{x}, \omega_i), -\omega_i)\cos\theta_i\,"
                          r" d\omega_i", errata=("E4.2-5", "E4.2-6")),
    "def-4.2.3": Equation(r"A_{\mathbf{x}} = \frac{1}{\pi}\int_\Omega V(\mathbf{x}, \omega)\cos\theta\, d\omega"),
    "sec-4.2.1-uniform-estimator": Equation(r"L_s \approx L_e + \frac{1}{2\pi N}\sum_{j=1}^N f_r L_s\cos\theta_j",
                                            corrected=r"L_s \approx L_e + \frac{2\pi}{N}\sum_{j=1}^N f_r"
                                            r" L_s\cos\theta_j",
                                            errata=("E4.2-2", "E4.2-3")),
    "sec-4.2.1-stratified-estimator": Equation(r"\langle F \rangle = \frac{1}{N}\sum_{j=1}^N \frac{f(\omega_j)}"
                                               r"{p(\omega_j)},\quad \xi_j \in \left[\frac{a}{n}, \frac{a + 1}{n}"
                                               r"\right) \times \left[\frac{b}{n}, \frac{b + 1}{n}\right)",
                                               errata=("E4.2-3",)),
    "sec-4.2.1-importance-estimator": Equation(r"\langle L_r \rangle = \frac{1}{N}\sum_{j=1}^N \frac{f_r(\omega_j)"
                                               r" L(\omega_j)\cos\theta_j}{p(\omega_j)},\quad p(\omega) ="
                                               r" \frac{\cos\theta}{\pi}"),
    "sec-4.2.1-lobe-estimator": Equation(r"p(\omega) = \frac{n + 1}{2\pi}(R(\omega_r) \cdot \omega)^n,\quad"
                                         r" \langle L_r \rangle = \frac{1}{N}\sum_{j=1}^N \frac{f_r(\omega_j)"
                                         r" L(\omega_j)\cos\theta_j}{p(\omega_j)}", errata=("E4.1-3",)),
    "sec-4.2.1-emitter-estimator": Equation(r"p_\omega = p_A\frac{\|\mathbf{x} - \mathbf{y}\|^2}{|\cos\theta_s|},"
                                            r"\quad \langle L_r \rangle = \frac{1}{N}\sum_{j=1}^N \frac{f_r L_e"
                                            r" \cos\theta_i}{p_\omega}"),
    "sec-4.2.1-mis-estimator": Equation(r"\langle L_r \rangle = \sum_{k} \frac{1}{N_k}\sum_{j=1}^{N_k} w_k(\omega_j)"
                                        r"\frac{f(\omega_j)}{p_k(\omega_j)},\quad w_k = \frac{N_k p_k}{\sum_l N_l"
                                        r" p_l}"),
    "sec-4.2.2-recursive-ray-tracing": Equation(r"L_s(\mathbf{x}, \omega_r, M) = L_e + \frac{1}{N}\sum_{j=1}^N"
                                                r" \frac{f_r(\mathbf{x}, \omega_j, \omega_r) L_s(\mathbf{x}'_j,"
                                                r" -\omega_j, M - 1)\cos\theta_j}{p(\omega_j)}",
                                                errata=("E4.2-4", "E4.2-5")),
    "sec-4.2.2-path-tracing": Equation(r"L \approx \sum_{k=0}^{M} \left(\prod_{j=1}^{k} \frac{f_r(\omega_j)"
                                       r"\cos\theta_j}{p(\omega_j)}\right) L_e(\mathbf{x}_k)",
                                       errata=("E4.2-5", "E4.2-6")),
}
