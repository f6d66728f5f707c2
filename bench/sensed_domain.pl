:- module(bench_sensed_domain,
          [ sensed_domain_clauses/3     % +N, +Q, -Clauses
          ]).

/** <module> The sensed graded domain of the graded benchmarks

bench_graded_online.pl and bench_graded_exact.pl load the same domain:
N columns c(1..N), each with a graded quantity h(I) on a scale of Q
qualities (q0 = {0}, then widths of 4), an action put(I) (+1) and a
sensing action look(I) with border noise 0.1.
*/

%!  sensed_domain_clauses(+N:integer, +Q:integer, -Clauses:list) is det.
%
%   The clauses of the domain of N quantities on a Q-quality scale.

sensed_domain_clauses(N, Q, Clauses) :-
    Top is Q - 1,
    findall(q(Name, Low, High),
            ( between(0, Top, K),
              format(atom(Name), "q~w", [K]),
              ( K =:= 0 -> Low = 0, High = 0 ; Low is 4*(K-1) + 1, High is 4*K ) ),
            Scale),
    Clauses = [ (c(I) :- between(1, N, I)),
                (prim_action(put(I)) :- c(I)),
                (prim_action(look(I)) :- c(I)),
                (graded(h(I), scale(Scale)) :- c(I)),
                graded_effect(put(I), h(I), +1),
                graded_senses(look(I), h(I), noise(0.1)),
                (graded_initially(h(I), q0) :- c(I)),
                poss(put(_), true),
                poss(look(_), true),
                proc(main, [put(1), look(1)])
              ].
