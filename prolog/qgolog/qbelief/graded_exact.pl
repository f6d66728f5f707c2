:- module(qgolog_qbelief_graded_exact,
          [ exact_helper_clauses/1,     % -Clauses
            exact_shifted/3             % +K, +Expr, -Shifted
          ]).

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
