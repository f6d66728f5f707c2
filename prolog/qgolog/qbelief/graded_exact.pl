:- module(qgolog_qbelief_graded_exact,
          [ exact_helper_clauses/1,     % -Clauses
            exact_shifted/3             % +K, +Expr, -Shifted
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Shared parts of the exact graded models (interval, probability)

The generators qgolog_qbelief_graded_interval and
qgolog_qbelief_graded_probability write causal laws whose conditions
call a few static predicates (and every model checks the quality of a
graded_initially/2 rule with qgolog_graded_seen/6 when the domain is
loaded); this module writes those predicates as
clauses of the domain (so they are checked by the loader's sandbox like
any clause of the file, and need nothing of qbelief at run time):

    qgolog_graded_best(Pairs, Main0, Main)
        the main belief: the quality (or `above`) of largest degree; on
        a tie Main0 when it is tied, else the first (lowest) tied one:
        degrees_main/3 of qgolog_qbelief_interval
    qgolog_graded_iv_main(Id, Low, High, Main0, Main)
        the main belief of the interval Low..High (expressions)
    qgolog_graded_iv_share(Low, High, Lo, Hi, Share)
        the share of the counts Low..High (expressions) inside Lo..Hi
    qgolog_graded_pd_shift(Dist0, K, Dist)
        every count N of Dist0 moved to max(0, N+K), equal counts merged
    qgolog_graded_pd_mass(Dist0, K, Lo, Hi, Mass)
        the mass of Dist0 shifted by K in Lo..Hi (Hi = -1: no top)
    qgolog_graded_pd_main(Id, Dist0, K, Main0, Main)
        the main belief of Dist0 shifted by K
    qgolog_graded_uniform(Lo, Hi, Dist)
        the uniform distribution over Lo..Hi
    qgolog_graded_seen(Id, H, Seen, Src, Lo, Hi)
        Seen is a quality of the scale of family Id (Lo..Hi its counts);
        else a located error naming the quantity and the qualities

and, for sensing (qgolog_qbelief_graded_sensing), the observation of
qgolog_qbelief_model:model_observe/6 with the border noise of
qgolog_qbelief_noise:

    qgolog_graded_seen_span(Id, Q, E, J, SLo, SHi)
        Q is the J-th quality (from 0) of family Id, and SLo..SHi the
        counts that can be seen as Q with noise E (SHi = -1: no top);
        fails if Q is no quality of the scale
    qgolog_graded_iv_seen(Id, H, J, SLo, SHi, L0, U0, L, U)
        the interval L0..U0 (expressions) intersected with SLo..SHi
    qgolog_graded_iv_seen_main(Id, J, L, U, Main)
        the main belief of L..U after seeing the J-th quality (ties go
        to it)
    qgolog_graded_pd_seen(Id, H, J, E, Dist0, Dist)
        Dist0 conditioned on seeing the J-th quality with noise E
    qgolog_graded_pd_seen_main(Id, J, Dist, Main)
        the main belief of Dist after seeing the J-th quality
    qgolog_graded_likelihood(Qs, Top, E, J, N, P)
        the probability of seeing the J-th quality of Qs from count N

An observation that no possible count can give (the belief is
contradicted: a sensor noisier than declared, an action that slipped or
failed unnoticed) raises
`qgolog(graded_inconsistent_observation(H, Q, Belief))`, as
model_observe/6 raises qgolog(inconsistent_observation(Q, B)).

They read the scale of family Id from the fact
`qgolog_graded_qualities(Id, [q(Name, Lo, Hi), ...], Top)` that
qgolog_qbelief_graded writes for every graded/2 declaration.
*/

%!  exact_helper_clauses(-Clauses:list) is det.
%
%   The static predicates of the module documentation, as clauses.

exact_helper_clauses(Clauses) :-
    findall(C, helper(C), Clauses).

%!  exact_shifted(+K:integer, +Expr, -Shifted) is det.
%
%   The arithmetic expression of a count Expr after an effect K: counts
%   never go below 0 (a take from an empty column moves nothing), and
%   have no top (counts above the scale are possible).

exact_shifted(K, E, max(0, E + K)).

helper((qgolog_graded_best(Pairs, Main0, Main) :-
            qgolog_graded_max(Pairs, 0, Max),
            (   memberchk(Main0-D0, Pairs), D0 =:= Max
            ->  Main = Main0
            ;   qgolog_graded_first(Pairs, Max, Main)
            ))).
helper(qgolog_graded_max([], M, M)).
helper((qgolog_graded_max([_-D|Ps], M0, M) :-
            M1 is max(M0, D),
            qgolog_graded_max(Ps, M1, M))).
helper((qgolog_graded_first([Q-D|Ps], Max, Main) :-
            (   D =:= Max
            ->  Main = Q
            ;   qgolog_graded_first(Ps, Max, Main)
            ))).
helper((qgolog_graded_iv_main(Id, L0, H0, Main0, Main) :-
            L is L0,
            H is H0,
            W is H - L + 1,
            qgolog_graded_qualities(Id, Qs, Top),
            qgolog_graded_iv_pairs(Qs, L, H, W, Pairs0),
            A is max(0, H - max(L, Top + 1) + 1),
            qgolog_graded_above(A, W, Pairs0, Pairs),
            qgolog_graded_best(Pairs, Main0, Main))).
helper((qgolog_graded_iv_share(L0, H0, Lo, Hi, D) :-
            L is L0,
            H is H0,
            D is max(0, min(H, Hi) - max(L, Lo) + 1) rdiv (H - L + 1))).
helper(qgolog_graded_iv_pairs([], _, _, _, [])).
helper((qgolog_graded_iv_pairs([q(N, Lo, Hi)|Qs], L, H, W, [N-D|Ps]) :-
            D is max(0, min(H, Hi) - max(L, Lo) + 1) rdiv W,
            qgolog_graded_iv_pairs(Qs, L, H, W, Ps))).
helper((qgolog_graded_above(A, W, Pairs0, Pairs) :-
            (   A > 0
            ->  D is A rdiv W,
                append(Pairs0, [above-D], Pairs)
            ;   Pairs = Pairs0
            ))).
helper((qgolog_graded_pd_shift(D0, K, D) :-
            qgolog_graded_pd_moved(D0, K, D1),
            qgolog_graded_pd_merged(D1, D))).
helper(qgolog_graded_pd_moved([], _, [])).
helper((qgolog_graded_pd_moved([N0-P|Ps], K, [N-P|Qs]) :-
            N is max(0, N0 + K),
            qgolog_graded_pd_moved(Ps, K, Qs))).
helper(qgolog_graded_pd_merged([], [])).
helper(qgolog_graded_pd_merged([X], [X])).
helper((qgolog_graded_pd_merged([N-P, M-Q|Rest], Out) :-
            (   N =:= M
            ->  R is P + Q,
                qgolog_graded_pd_merged([N-R|Rest], Out)
            ;   Out = [N-P|Out1],
                qgolog_graded_pd_merged([M-Q|Rest], Out1)
            ))).
helper((qgolog_graded_pd_mass(D, K, Lo, Hi, M) :-
            qgolog_graded_pd_mass_(D, K, Lo, Hi, 0, M))).
helper(qgolog_graded_pd_mass_([], _, _, _, M, M)).
helper((qgolog_graded_pd_mass_([N0-P|Ps], K, Lo, Hi, M0, M) :-
            N is max(0, N0 + K),
            (   N >= Lo, ( Hi < 0 -> true ; N =< Hi )
            ->  M1 is M0 + P
            ;   M1 = M0
            ),
            qgolog_graded_pd_mass_(Ps, K, Lo, Hi, M1, M))).
helper((qgolog_graded_pd_main(Id, D0, K, Main0, Main) :-
            qgolog_graded_pd_shift(D0, K, D),
            qgolog_graded_qualities(Id, Qs, Top),
            qgolog_graded_pd_pairs(Qs, D, Pairs0),
            Above is Top + 1,
            qgolog_graded_pd_mass(D, 0, Above, -1, A),
            qgolog_graded_above(A, 1, Pairs0, Pairs),
            qgolog_graded_best(Pairs, Main0, Main))).
helper(qgolog_graded_pd_pairs([], _, [])).
helper((qgolog_graded_pd_pairs([q(N, Lo, Hi)|Qs], D, [N-M|Ps]) :-
            qgolog_graded_pd_mass(D, 0, Lo, Hi, M),
            qgolog_graded_pd_pairs(Qs, D, Ps))).
helper((qgolog_graded_uniform(Lo, Hi, Dist) :-
            P is 1 rdiv (Hi - Lo + 1),
            qgolog_graded_uniform_(Lo, Hi, P, Dist))).
helper((qgolog_graded_uniform_(N, Hi, P, Dist) :-
            (   N > Hi
            ->  Dist = []
            ;   Dist = [N-P|Dist1],
                N1 is N + 1,
                qgolog_graded_uniform_(N1, Hi, P, Dist1)
            ))).
helper((qgolog_graded_seen(Id, H, Seen, Src, Lo, Hi) :-
            qgolog_graded_qualities(Id, Qs, _),
            (   memberchk(q(Seen, Lo0, Hi0), Qs)
            ->  Lo = Lo0,
                Hi = Hi0
            ;   qgolog_graded_names(Qs, Names),
                throw(error(qgolog(at(Src, graded_unknown_quality(H, Seen, Names))), _))
            ))).
helper(qgolog_graded_names([], [])).
helper((qgolog_graded_names([q(N, _, _)|Qs], [N|Ns]) :-
            qgolog_graded_names(Qs, Ns))).

                 /*******************************
                 *            SENSING           *
                 *******************************/

%   The quality to sense is found in the body of the generated senses/5
%   clause (it is the sensing outcome), so its conditions hold only
%   numbers and fluents: the counts that can be seen as the J-th quality
%   are its interval, widened by one count at each border with a
%   neighbour when E > 0, and unbounded upwards for the top quality
%   (interval_observe/5 of qgolog_qbelief_interval).

helper((qgolog_graded_seen_span(Id, Q, E, J, SLo, SHi) :-
            atom(Q),
            qgolog_graded_qualities(Id, Qs, Top),
            nth0(J, Qs, q(Q, Lo, Hi)),
            !,
            (   E > 0, Lo > 0
            ->  SLo is Lo - 1
            ;   SLo = Lo
            ),
            (   Hi =:= Top
            ->  SHi = -1
            ;   E > 0
            ->  SHi is Hi + 1
            ;   SHi = Hi
            ))).
helper((qgolog_graded_iv_seen(Id, H, J, SLo, SHi, L0, U0, L, U) :-
            L1 is L0,
            U1 is U0,
            L is max(L1, SLo),
            (   SHi < 0
            ->  U = U1
            ;   U is min(U1, SHi)
            ),
            (   L =< U
            ->  true
            ;   qgolog_graded_qualities(Id, Qs, _),
                nth0(J, Qs, q(Q, _, _)),
                format(string(B), "~w..~w", [L1, U1]),
                throw(error(qgolog(graded_inconsistent_observation(H, Q, B)), _))
            ))).
helper((qgolog_graded_iv_seen_main(Id, J, L, U, Main) :-
            qgolog_graded_qualities(Id, Qs, _),
            nth0(J, Qs, q(Q, _, _)),
            qgolog_graded_iv_main(Id, L, U, Q, Main))).
helper((qgolog_graded_pd_seen(Id, H, J, E, D0, D) :-
            qgolog_graded_qualities(Id, Qs, Top),
            qgolog_graded_pd_joint(D0, Qs, Top, E, J, D1, 0, Z),
            (   Z > 0
            ->  qgolog_graded_pd_scaled(D1, Z, D)
            ;   nth0(J, Qs, q(Q, _, _)),
                qgolog_graded_pd_support(D0, B),
                throw(error(qgolog(graded_inconsistent_observation(H, Q, B)), _))
            ))).
helper(qgolog_graded_pd_joint([], _, _, _, _, [], Z, Z)).
helper((qgolog_graded_pd_joint([N-P|Ps], Qs, Top, E, J, D, Z0, Z) :-
            qgolog_graded_likelihood(Qs, Top, E, J, N, L),
            (   L =:= 0
            ->  D = D1,
                Z1 = Z0
            ;   PL is P * L,
                D = [N-PL|D1],
                Z1 is Z0 + PL
            ),
            qgolog_graded_pd_joint(Ps, Qs, Top, E, J, D1, Z1, Z))).
helper(qgolog_graded_pd_scaled([], _, [])).
helper((qgolog_graded_pd_scaled([N-P|Ps], Z, [N-Q|Qs]) :-
            Q is P rdiv Z,
            qgolog_graded_pd_scaled(Ps, Z, Qs))).
helper((qgolog_graded_pd_support(D, B) :-
            D = [Lo-_|_],
            last(D, Hi-_),
            format(string(B), "~w..~w", [Lo, Hi]))).
helper((qgolog_graded_pd_seen_main(Id, J, D, Main) :-
            qgolog_graded_qualities(Id, Qs, _),
            nth0(J, Qs, q(Q, _, _)),
            qgolog_graded_pd_main(Id, D, 0, Q, Main))).
helper((qgolog_graded_likelihood(Qs, Top, E, J, N, P) :-
            length(Qs, Len),
            Last is Len - 1,
            (   N > Top
            ->  ( J =:= Last -> P = 1 ; P = 0 )
            ;   nth0(K, Qs, q(_, Lo, Hi)),
                N >= Lo,
                N =< Hi
            ->  (   J =:= K
                ->  ( N =:= Lo, K > 0 -> PD = E ; PD = 0 ),
                    ( N =:= Hi, K < Last -> PU = E ; PU = 0 ),
                    P is 1 - PD - PU
                ;   J =:= K - 1, N =:= Lo
                ->  P = E
                ;   J =:= K + 1, N =:= Hi
                ->  P = E
                ;   P = 0
                )
            ;   P = 0
            ))).

