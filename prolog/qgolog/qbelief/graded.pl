:- module(qgolog_qbelief_graded,
          [ graded_items/2              % +Items0, -Items
          ]).

/** <module> Graded quantities declared in a domain file

A domain file may declare hidden integer quantities that the agent sees
only through the qualities of a scale, and get the belief fluents of the
paper's triangular model generated (docs/GRADED.md):

    graded(height(C), scale(paper)) :- col(C).
    graded_effect(move(X,_), height(X), -1).
    graded_effect(move(_,Y), height(Y), +1).
    graded_effect(A, Q, K, Cond).            % only where Cond holds
    graded_initially(height(1), medium).     % seen so at the start
    graded_goal(height(1), small).

A scale is `scale(paper)`, `scale(file(Path))` (JSON, relative to the
domain file) or `scale([q(zero,0,0), q(small,1,3), ...])`; the paper
model needs a zero quality {0} and then equal widths G.  For each
declared quantity H the generator writes

    prim_fluent(degree(H, Q))   one per quality Q of its scale
    prim_fluent(belief(H))      the main belief
    prim_fluent(belief_position(H))   the position P below
    causal_val/4 laws           for every graded_effect/3,4
    initially/2                 from graded_initially/2
    proc(believed(H, Q), belief(H) = Q)
    proc(reached(H, Q), degree(H, Q) > 0.5)
    proc(graded_goals, ...)     every graded_goal/2 reached

and replaces `N^graded_steps_needed(N)` in procedures by a lower bound on
the actions still needed, for shortest/2.  The laws are the paper's: the
belief sits at a position P in steps of 1/G (G*j for a quantity seen as
the j-th quality); an effect of K moves P by K, saturating at 0 and at the
top prototype; degrees are d_k = max(0, 1 - |P - G*k| / G) (exact
rationals); the main belief is the quality of largest degree, on a tie
(0.5 / 0.5) its previous value: the law for `belief(H) = Qk` fires when
2*|P - G*k| < G.

This module registers the hook qgolog_golog_domain:domain_items_expansion/2,
so loading it is enough for every domain loader to accept the
declarations.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/qbelief/scale)).
:- use_module(library(qgolog/qbelief/graded_sensing)).
:- use_module(library(qgolog/golog/domain), []).

:- multifile prolog:message//1.
:- multifile qgolog_golog_domain:domain_items_expansion/2.

qgolog_golog_domain:domain_items_expansion(Items0, Items) :-
    graded_items(Items0, Items).

%!  graded_items(+Items0:list, -Items:list) is semidet.
%
%   Items0 are `item(Term, Src)` of a domain (Src `src(File, Line)`);
%   Items the same with the graded declarations replaced by the clauses
%   they generate.  Fails if Items0 declares no graded quantity (and
%   names none of the graded declarations).
%
%   @error qgolog(at(Src, What)) for a bad graded declaration.

graded_items(Items0, Items) :-
    must_be(list, Items0),
    partition(graded_item, Items0, Graded, Plain0),
    Graded \== [],
    include(decl_item(graded), Graded, QItems),
    foldl(quantity, QItems, Qs, 1, _),
    (   Qs == []
    ->  Graded = [item(_, Src)|_],
        at(Src, graded_no_quantity)
    ;   true
    ),
    maplist(check_names(Qs), Items0),
    exclude(decl_item(graded), Graded, Others0),
    exclude(decl_item(graded_senses), Others0, Others),
    maplist(generated(Qs), Others, Gen0),
    graded_sensing_items(Qs, Graded, SensingItems),
    append(Gen0, [SensingItems], Gen2),
    append(Gen2, Gen1),
    quantity_clauses(Qs, QClauses),
    goal_clauses(Qs, Graded, Plain0, Plain, GoalClauses),
    append([Plain, QClauses, Gen1, GoalClauses], Items).

graded_item(item(T, _)) :-
    clause_head(T, H),
    callable(H),
    functor(H, N, A),
    graded_decl(N/A).

graded_decl(graded/2).
graded_decl(graded_effect/3).
graded_decl(graded_effect/4).
graded_decl(graded_initially/2).
graded_decl(graded_goal/2).
graded_decl(graded_senses/2).
graded_decl(graded_senses/3).

decl_item(N, item(T, _)) :-
    clause_head(T, H),
    functor(H, N, _).

clause_head(T, H) :-
    nonvar(T),
    (   T = (H :- _)
    ->  true
    ;   H = T
    ).

clause_body(T, B) :-
    (   T = (_ :- B0)
    ->  B = B0
    ;   B = true
    ).

%   quantity(+Item, -q(Id, Head, Body, Scale, G, Src), +Id0, -Id)

quantity(item(T, Src), q(Id, H, B, Scale, G, Src), Id, Id1) :-
    Id1 is Id + 1,
    clause_head(T, graded(H, Spec)),
    clause_body(T, B),
    (   callable(H), \+ atom(H)
    ->  true
    ;   at(Src, graded_bad_quantity(H))
    ),
    in_src(Src, spec_scale(Spec, Src, Scale)),
    in_src(Src, scale_granularity(Scale, G)).

spec_scale(Spec, _, _) :-
    var(Spec),
    !,
    throw(error(qgolog(graded_bad_scale_spec(Spec)), _)).
spec_scale(scale(paper), _, Scale) :-
    !,
    paper_scale(Scale).
spec_scale(scale(file(F)), src(File, _), Scale) :-
    (   atom(F)
    ;   string(F)
    ),
    !,
    (   File = clauses(_)
    ->  Path = F
    ;   absolute_file_name(F, Path, [relative_to(File)])
    ),
    scale_from_file(Path, Scale).
spec_scale(scale(Qs), _, Scale) :-
    is_list(Qs),
    !,
    (   maplist(inline_quality, Qs, Ds)
    ->  true
    ;   throw(error(qgolog(graded_bad_scale_spec(scale(Qs))), _))
    ),
    catch(scale_from_json(_{name:inline, qualities:Ds}, Scale),
          error(qgolog(bad_scale(_, Why)), _),
          throw(error(qgolog(bad_scale(inline, Why)), _))).
spec_scale(Spec, _, _) :-
    throw(error(qgolog(graded_bad_scale_spec(Spec)), _)).

inline_quality(q(N, L, H), _{name:N, min:L, max:H}) :-
    atom(N).

%   The quantity declaration a quantity term H belongs to.

quantity_of(Qs, H, Src, Q) :-
    (   nonvar(H),
        member(Q, Qs),
        Q = q(_, H0, _, _, _, _),
        \+ H \= H0
    ->  true
    ;   at(Src, graded_undeclared(H))
    ).

scale_names(q(_, _, _, Scale, _, _), Names) :-
    scale_quality_names(Scale, Names).

%   A quality named with a quantity must be one of its scale.

check_quality(Q, H, Quality, Src) :-
    scale_names(Q, Names),
    (   var(Quality)
    ->  true
    ;   memberchk(Quality, Names)
    ->  true
    ;   at(Src, graded_unknown_quality(H, Quality, Names))
    ).

%   Every believed/2, reached/2 in the file, and every graded_goal/2 and
%   graded_initially/2, names a declared quantity and one of its qualities.

check_names(Qs, item(T, Src)) :-
    forall(( sub_term(S, T),
             nonvar(S),
             quality_use(S, H, Quality),
             nonvar(H)
           ),
           ( quantity_of(Qs, H, Src, Q),
             check_quality(Q, H, Quality, Src)
           )).

quality_use(believed(H, Q), H, Q).
quality_use(reached(H, Q), H, Q).
quality_use(graded_goal(H, Q), H, Q).
quality_use(graded_initially(H, Q), H, Q).

                 /*******************************
                 *          GENERATION          *
                 *******************************/

%   Clauses of every quantity: fluents, conditions, and (once) the
%   helper predicates and the scale facts.

quantity_clauses(Qs, Items) :-
    maplist(one_quantity, Qs, Items0),
    append(Items0, Items1),
    Qs = [q(_, _, _, _, _, Src)|_],
    findall(item(C, Src), helper_clause(C), Helpers),
    append(Items1, Helpers, Items).

one_quantity(q(Id, H, B, Scale, G, Src), Items) :-
    scale_quality_names(Scale, Names),
    length(Names, N),
    Top is N - 1,
    findall(item(C, Src),
            (   member(Q, Names),
                C = (prim_fluent(degree(H, Q)) :- B)
            ;   C = (prim_fluent(belief(H)) :- B)
            ;   C = (prim_fluent(belief_position(H)) :- B)
            ;   C = qgolog_graded_scale(Id, G, Top, Names)
            ;   C = proc(believed(H, Q1), belief(H) = Q1)
            ;   C = proc(reached(H, Q2), degree(H, Q2) > 0.5)
            ),
            Items0),
    copy_term(Items0, Items).

%   generated(+Qs, +Item, -Items): the clauses of one effect or initial
%   declaration.

generated(Qs, item(T, Src), Items) :-
    clause_head(T, Head),
    clause_body(T, Body),
    generated(Head, Body, Qs, Src, Items).

generated(graded_effect(A, H, K), Body, Qs, Src, Items) :-
    !,
    generated(graded_effect(A, H, K, true), Body, Qs, Src, Items).
generated(graded_effect(A, H, K0, Cond), Body, Qs, Src, Items) :-
    !,
    fact_only(Body, Src),
    effect_size(K0, Src, K),
    quantity_of(Qs, H, Src, Q),
    Q = q(_, _, _, Scale, G, _),
    scale_quality_names(Scale, Names),
    length(Names, N),
    Top is N - 1,
    GTop is G*Top,
    P = max(0, min(GTop, belief_position(H) + K)),
    Position = item(causal_val(A, belief_position(H), V0, and(Cond, V0 is P)),
                    Src),
    findall(item(causal_val(A, degree(H, Qk), V,
                            and(Cond, V is max(0, G - abs(P - G*I)) rdiv G)),
                 Src),
            nth0(I, Names, Qk),
            Laws),
    findall(item(causal_val(A, belief(H), Qk,
                            and(Cond, 2*abs(P - G*I) < G)),
                 Src),
            nth0(I, Names, Qk),
            Mains),
    append([[Position], Laws, Mains], Items).
generated(graded_initially(H, Seen), Body, Qs, Src, Items) :-
    !,
    quantity_of(Qs, H, Src, Q),
    Q = q(Id, _, _, _, _, _),
    scale_names(Q, Names),
    findall(item(C, Src),
            (   member(Qk, Names),
                C = (initially(degree(H, Qk), D) :-
                        Body, ( Seen == Qk -> D = 1 ; D = 0 ))
            ;   C = (initially(belief(H), Seen) :- Body)
            ;   C = (initially(belief_position(H), P) :-
                        Body,
                        qgolog_graded_scale(Id, G, _, Names),
                        nth0(J, Names, Seen),
                        P is G*J)
            ),
            Items).
generated(graded_goal(_, _), Body, _, Src, []) :-
    !,
    fact_only(Body, Src).

fact_only(Body, Src) :-
    (   Body == true
    ->  true
    ;   at(Src, graded_rule)
    ).

effect_size(K0, Src, K) :-
    (   integer(K0)
    ->  K = K0
    ;   nonvar(K0), K0 = +(K1), integer(K1)
    ->  K = K1
    ;   at(Src, graded_bad_effect(K0))
    ).

%   The goal: proc(graded_goals, ...) and the bound for shortest/2.

goal_clauses(Qs, Graded, Plain0, Plain, Items) :-
    include(decl_item(graded_goal), Graded, GoalItems),
    findall(reached(H, Q)-Src,
            member(item(graded_goal(H, Q), Src), GoalItems),
            Pairs),
    (   Pairs = [_-Src0|_]
    ->  true
    ;   Src0 = none
    ),
    findall(R, member(R-_, Pairs), Rs),
    findall(g(Id, belief_position(H), J),
            ( member(item(graded_goal(H, Q), S), GoalItems),
              quantity_of(Qs, H, S, QD),
              QD = q(Id, _, _, Scale, _, _),
              scale_quality_names(Scale, Names),
              nth0(J, Names, Q)
            ),
            Gs),
    effect_maxima(Graded, Down, Up),
    maplist(bound_item(Gs, Down, Up), Plain0, Plain),
    (   Src0 == none
    ->  Items = []
    ;   Items = [item(proc(graded_goals, and(Rs)), Src0)]
    ).

%   The most an action lowers (raises) the graded quantities together.

effect_maxima(Graded, Down, Up) :-
    findall(A-K,
            ( member(item(T, _), Graded),
              clause_head(T, E),
              (   E = graded_effect(A, _, K0)
              ;   E = graded_effect(A, _, K0, _)
              ),
              ( integer(K0) -> K = K0 ; K0 = +(K) )
            ),
            AKs),
    findall(D-U,
            ( member(A-_, AKs),
              aggregate_effects(A, AKs, D, U)
            ),
            DUs),
    foldl(max_du, DUs, 0-0, Down-Up).

aggregate_effects(A, AKs, D, U) :-
    findall(K, ( member(A1-K, AKs), A1 =@= A ), Ks),
    foldl(add_du, Ks, 0-0, D-U).

add_du(K, D0-U0, D-U) :-
    (   K < 0 -> D is D0 - K, U = U0 ; D = D0, U is U0 + K ).

max_du(D1-U1, D0-U0, D-U) :-
    D is max(D0, D1),
    U is max(U0, U1).

bound_item(Gs, Down, Up, item(T0, Src), item(T, Src)) :-
    mapsubterms(bound_term(Gs, Down, Up), T0, T).

bound_term(Gs, Down, Up, N^graded_steps_needed(N1),
           N^qgolog_graded_needed(Gs, Down, Up, N)) :-
    N1 == N.

                 /*******************************
                 *   HELPERS (domain clauses)   *
                 *******************************/

%   Static predicates added to every graded domain: the bound of
%   shortest/2, called with the belief_position fluents replaced by their
%   values.

helper_clause(C) :-
    member(C,
      [ (qgolog_graded_needed(Gs, Down, Up, N) :-
             qgolog_graded_need(Gs, 0, D, 0, U),
             qgolog_graded_ratio(D, Down, ND),
             qgolog_graded_ratio(U, Up, NU),
             N is max(ND, NU)),
        qgolog_graded_need([], D, D, U, U),
        (qgolog_graded_need([g(Id, P, J)|Gs], D0, D, U0, U) :-
             qgolog_graded_scale(Id, G, Top, _),
             Low is max(0, G*J - (G-1)//2),
             High is min(G*Top, G*J + (G-1)//2),
             D1 is D0 + max(0, P - High),
             U1 is U0 + max(0, Low - P),
             qgolog_graded_need(Gs, D1, D, U1, U)),
        (qgolog_graded_ratio(Need, Per, N) :-
             (   Need =:= 0 -> N = 0
             ;   Per =:= 0 -> N = 1000000
             ;   N is (Need + Per - 1) // Per
             ))
      ]).

                 /*******************************
                 *            ERRORS            *
                 *******************************/

at(Src, What) :-
    throw(error(qgolog(at(Src, What)), _)).

in_src(Src, Goal) :-
    catch(Goal, error(qgolog(What), C),
          throw(error(qgolog(at(Src, What)), C))).

prolog:message(error(qgolog(graded_undeclared(H)), _)) -->
    [ '~p is not a declared graded quantity (declare it with graded/2).'-[H] ].
prolog:message(error(qgolog(graded_unknown_quality(H, Q, Names)), _)) -->
    { atomic_list_concat(Names, ', ', List) },
    [ '~p names the quality ~q, which the scale of ~p does not have (it has: ~w).'-[H, Q, H, List] ].
prolog:message(error(qgolog(graded_bad_scale_spec(Spec)), _)) -->
    [ '~p is no scale: write scale(paper), scale(file(Path)) or scale([q(Name, Min, Max), ...]).'-[Spec] ].
prolog:message(error(qgolog(graded_bad_quantity(H)), _)) -->
    [ 'the graded quantity ~p must be a compound term such as height(C).'-[H] ].
prolog:message(error(qgolog(graded_bad_effect(K)), _)) -->
    [ 'the effect size ~p of a graded_effect must be an integer.'-[K] ].
prolog:message(error(qgolog(graded_rule), _)) -->
    [ 'graded_effect and graded_goal declarations must be facts (put a condition in graded_effect/4).' ].
prolog:message(error(qgolog(graded_no_quantity), _)) -->
    [ 'graded declarations need a graded(Quantity, scale(...)) declaration.' ].
