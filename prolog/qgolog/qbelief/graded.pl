:- module(qgolog_qbelief_graded,
          [ graded_items/2,             % +Items0, -Items
            with_graded_model/2         % +Model, :Goal
          ]).

:- set_prolog_flag(optimise, true).     % compiled arithmetic, this file only

/** <module> Graded quantities declared in a domain file

A domain file may declare hidden integer quantities that the agent sees
only through the qualities of a scale, and get belief fluents generated
(docs/GRADED.md):

    graded(height(C), scale(paper)) :- col(C).
    graded_effect(move(X,_), height(X), -1).
    graded_effect(move(_,Y), height(Y), +1).
    graded_effect(A, Q, K, Cond).            % only where Cond holds
    graded_initially(height(1), medium).     % seen so at the start
    graded_goal(height(1), small).
    graded_model(interval).                  % paper (default), interval, probability
    graded_confidence(9r10).                 % probability: believed/reached at >= C (default 1)

A scale is `scale(paper)`, `scale(file(Path))` (JSON, relative to the
domain file) or `scale([q(zero,0,0), q(small,1,3), ...])`; the paper
model needs a zero quality {0} and then equal widths G.  For each
declared quantity H this module parses and checks the declarations and
writes, for every model,

    prim_fluent(degree(H, Q))   one per quality Q of its scale
    prim_fluent(belief(H))      the main belief
    initially/2                 from graded_initially/2
    proc(graded_goals, ...)     every graded_goal/2 reached
    qgolog_graded_quantity(H, Model, Names) :- Body.
    qgolog_graded_qualities(Id, [q(Name, Lo, Hi), ...], Top).

(the last two for front ends: qgolog_qbelief_graded_beliefs), and
replaces `N^graded_steps_needed(N)` in procedures by a lower bound on
the actions still needed, for shortest/2.  The model's own fluents, its
causal laws for every graded_effect/3,4, `believed/2` and `reached/2`
are written by qgolog_qbelief_graded_paper (the paper's triangular
laws), qgolog_qbelief_graded_interval and
qgolog_qbelief_graded_probability (the exact models).
with_graded_model/2 overrides the file's model while domains are loaded
(`qgolog run --model M`).

This module registers the hook qgolog_golog_domain:domain_items_expansion/2,
so loading it is enough for every domain loader to accept the
declarations.
*/

:- use_module(library(error)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(qgolog/qbelief/scale)).
:- reexport(library(qgolog/qbelief/graded_choice), [with_graded_model/2]).
:- use_module(library(qgolog/qbelief/graded_choice), [graded_model_choice/3]).
:- use_module(library(qgolog/qbelief/graded_exact)).
:- use_module(library(qgolog/qbelief/graded_paper)).
:- use_module(library(qgolog/qbelief/graded_interval)).
:- use_module(library(qgolog/qbelief/graded_probability)).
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
    domain_model(Graded, Model),
    include(decl_item(graded), Graded, QItems),
    foldl(quantity(Model), QItems, Qs, 1, _),
    (   Qs == []
    ->  Graded = [item(_, Src)|_],
        at(Src, graded_no_quantity)
    ;   true
    ),
    maplist(check_names(Qs), Items0),
    exclude(model_decl, Graded, Others0),
    exclude(decl_item(graded), Others0, Others1),
    exclude(decl_item(graded_senses), Others1, Others),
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
graded_decl(graded_model/1).
graded_decl(graded_confidence/1).

model_decl(Item) :-
    (   decl_item(graded_model, Item)
    ->  true
    ;   decl_item(graded_confidence, Item)
    ).

%   domain_model(+Graded, -Model): the model of the domain
%   (qgolog_qbelief_graded_choice).

domain_model(Graded, Model) :-
    include(decl_item(graded_model), Graded, MItems),
    include(decl_item(graded_confidence), Graded, CItems),
    graded_model_choice(MItems, CItems, Model).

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

%   quantity(+Model0, +Item, -q(Id, Head, Body, Scale, Model, Src), +Id0, -Id)
%   Model is Model0 with the granularity of paper(G) bound.

quantity(Model0, item(T, Src), q(Id, H, B, Scale, Model, Src), Id, Id1) :-
    Id1 is Id + 1,
    clause_head(T, graded(H, Spec)),
    clause_body(T, B),
    (   callable(H), \+ atom(H)
    ->  true
    ;   at(Src, graded_bad_quantity(H))
    ),
    in_src(Src, spec_scale(Spec, Src, Scale)),
    copy_term(Model0, Model),
    model_scale(Model, Scale, Src).

%   The paper model needs a scale with a zero {0} and equal widths; the
%   exact models take any scale, but `above` names their counts above
%   the top, so no quality may be called so.
model_scale(paper(G), Scale, Src) :-
    in_src(Src, scale_granularity(Scale, G)).
model_scale(interval, Scale, Src) :-
    exact_scale(Scale, Src).
model_scale(probability(_), Scale, Src) :-
    exact_scale(Scale, Src).

exact_scale(Scale, Src) :-
    scale_quality_names(Scale, Names),
    (   memberchk(above, Names)
    ->  at(Src, graded_above_quality)
    ;   true
    ).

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
    Qs = [q(_, _, _, _, Model, Src)|_],
    (   Model = paper(_)
    ->  Which = paper
    ;   Which = exact
    ),
    findall(item(C, Src), helper_clause(Which, C), Helpers),
    append(Items1, Helpers, Items).

one_quantity(q(Id, H, B, Scale, Model, Src), Items) :-
    scale_quality_names(Scale, Names),
    scale_top_count(Scale, TopCount),
    model_name(Model, MName),
    findall(item(C, Src),
            (   member(Q, Names),
                C = (prim_fluent(degree(H, Q)) :- B)
            ;   C = (prim_fluent(belief(H)) :- B)
            ;   C = (qgolog_graded_quantity(H, MName, Names) :- B)
            ;   C = qgolog_graded_qualities(Id, Scale.qualities, TopCount)
            ;   model_quantity_clause(Model, Id, H, B, Names, C)
            ),
            Items0),
    copy_term(Items0, Items).

model_name(paper(_), paper).
model_name(interval, interval).
model_name(probability(C), probability(C)).

model_quantity_clause(paper(G), Id, H, B, Names, C) :-
    paper_quantity_clauses(G, Id, H, B, Names, Cs),
    member(C, Cs).
model_quantity_clause(interval, _, H, B, _, C) :-
    interval_quantity_clauses(H, B, Cs),
    member(C, Cs).
model_quantity_clause(probability(Conf), _, H, B, _, C) :-
    probability_quantity_clauses(H, B, Conf, Cs),
    member(C, Cs).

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
    Q = q(Id, _, _, Scale, Model, _),
    effect_items(Model, Id, Scale, A, H, K, Cond, Src, Items).
generated(graded_initially(H, Seen), Body, Qs, Src, Items) :-
    !,
    (   var(H)
    ->  at(Src, graded_initially_var)
    ;   true
    ),
    quantity_of(Qs, H, Src, Q),
    Q = q(Id, _, _, Scale, Model, _),
    scale_names(Q, Names),
    (   Body == true, ground(H), atom(Seen)
    ->  initial_facts(Model, Scale, H, Seen, Facts),
        src_items(Facts, Src, Items)
    ;   initial_rules(Model, Id, Names, H, Seen, Body, Src, Items)
    ).
generated(graded_goal(_, _), Body, _, Src, []) :-
    !,
    fact_only(Body, Src).

%   A ground graded_initially fact (its quality checked by check_names/2)
%   gives initial facts; a rule gives rules, which check the quality
%   their body gives when the domain is loaded.

initial_facts(Model, Scale, H, Seen, Facts) :-
    scale_quality_names(Scale, Names),
    findall(F,
            (   member(Qk, Names),
                ( Seen == Qk -> D = 1 ; D = 0 ),
                F = initially(degree(H, Qk), D)
            ;   F = initially(belief(H), Seen)
            ;   model_initial_fact(Model, Scale, H, Seen, F)
            ),
            Facts).

model_initial_fact(paper(G), Scale, H, Seen, F) :-
    paper_initial_facts(G, Scale, H, Seen, Fs),
    member(F, Fs).
model_initial_fact(interval, Scale, H, Seen, F) :-
    interval_initial_facts(Scale, H, Seen, Fs),
    member(F, Fs).
model_initial_fact(probability(_), Scale, H, Seen, F) :-
    probability_initial_facts(Scale, H, Seen, Fs),
    member(F, Fs).

initial_rules(Model, Id, Names, H, Seen, Body, Src, Items) :-
    findall(item(C, Src),
            (   member(Qk, Names),
                C = (initially(degree(H, Qk), D) :-
                        Body, ( Seen == Qk -> D = 1 ; D = 0 ))
            ;   C = (initially(belief(H), Seen) :-
                        Body,
                        qgolog_graded_seen(Id, H, Seen, Src, _, _))
            ;   model_initial_clause(Model, Id, H, Seen, Body, Src, C)
            ),
            Items).

model_initial_clause(paper(_), Id, H, Seen, Body, _, C) :-
    paper_initial_clauses(Id, H, Seen, Body, Cs),
    member(C, Cs).
model_initial_clause(interval, Id, H, Seen, Body, Src, C) :-
    interval_initial_clauses(Id, H, Seen, Body, Src, Cs),
    member(C, Cs).
model_initial_clause(probability(_), Id, H, Seen, Body, Src, C) :-
    probability_initial_clauses(Id, H, Seen, Body, Src, Cs),
    member(C, Cs).

effect_items(interval, Id, Scale, A, H, K, Cond, Src, Items) :-
    !,
    interval_effect_clauses(Id, Scale, A, H, K, Cond, Cs),
    src_items(Cs, Src, Items).
effect_items(probability(_), Id, Scale, A, H, K, Cond, Src, Items) :-
    !,
    probability_effect_clauses(Id, Scale, A, H, K, Cond, Cs),
    src_items(Cs, Src, Items).
effect_items(paper(_), Id, Scale, A, H, K, Cond, Src, Items) :-
    paper_effect_clauses(Id, Scale, A, H, K, Cond, Cs),
    src_items(Cs, Src, Items).

src_items(Cs, Src, Items) :-
    findall(item(C, Src), member(C, Cs), Items).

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
    findall(GT,
            ( member(item(graded_goal(H, Q), S), GoalItems),
              quantity_of(Qs, H, S, QD),
              QD = q(_, _, _, Scale, Model, _),
              goal_term(Model, Scale, H, Q, GT)
            ),
            Gs),
    effect_maxima(Graded, Down, Up),
    maplist(bound_item(Gs, Down, Up), Plain0, Plain),
    (   Src0 == none
    ->  Items = []
    ;   Items = [item(proc(graded_goals, and(Rs)), Src0)]
    ).

%   goal_term(+Model, +Scale, +H, +Q, -Term): what the bound needs of
%   the goal that H reach Q.  g(A, B, Lo, Hi): A must come down to Hi
%   and B up to Lo (paper: the belief position, whose degree of Q is
%   above 0.5 in Lo..Hi; interval: the highest and lowest possible
%   count); d(Dist, Lo, Hi, Whole): the support of the distribution must
%   lie in Lo..Hi (Whole = 1) or meet it.

goal_term(paper(G), Scale, H, Q, T) :-
    paper_goal_term(G, Scale, H, Q, T).
goal_term(interval, Scale, H, Q, T) :-
    scale_quality_interval(Scale, Q, Lo, Hi),
    interval_goal_term(H, Lo, Hi, T).
goal_term(probability(C), Scale, H, Q, T) :-
    scale_quality_interval(Scale, Q, Lo, Hi),
    probability_goal_term(H, Lo, Hi, C, T).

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
%   shortest/2, called with the fluents of its goal terms (goal_term/5)
%   replaced by their values; and those of qgolog_qbelief_graded_exact.

helper_clause(exact, C) :-
    exact_helper_clauses(Cs),
    member(C, Cs).
helper_clause(paper, C) :-
    exact_helper_clauses(Cs),
    member(C, Cs),
    C = (H :- _),
    functor(H, N, _),
    memberchk(N, [qgolog_graded_seen, qgolog_graded_names]).
helper_clause(paper, C) :-
    exact_helper_clauses(Cs),
    member(C, Cs),
    C = qgolog_graded_names(_, _).
helper_clause(_, C) :-
    member(C,
      [ (qgolog_graded_needed(Gs, Down, Up, N) :-
             qgolog_graded_need(Gs, 0, D, 0, U),
             qgolog_graded_ratio(D, Down, ND),
             qgolog_graded_ratio(U, Up, NU),
             N is max(ND, NU)),
        qgolog_graded_need([], D, D, U, U),
        (qgolog_graded_need([G|Gs], D0, D, U0, U) :-
             qgolog_graded_goal_span(G, A, B, Lo, Hi),
             D1 is D0 + max(0, A - Hi),
             U1 is U0 + max(0, Lo - B),
             qgolog_graded_need(Gs, D1, D, U1, U)),
        qgolog_graded_goal_span(g(A, B, Lo, Hi), A, B, Lo, Hi),
        (qgolog_graded_goal_span(d(Dist, Lo, Hi, Whole), A, B, Lo, Hi) :-
             Dist = [Min-_|_],
             last(Dist, Max-_),
             (   Whole =:= 1
             ->  A = Max, B = Min
             ;   A = Min, B = Max
             )),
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
    [ 'graded_effect, graded_goal, graded_model and graded_confidence declarations must be facts (put a condition in graded_effect/4).' ].
prolog:message(error(qgolog(graded_above_quality), _)) -->
    [ 'the exact models name the counts above the top of a scale `above`, so no quality may be called above.' ].
prolog:message(error(qgolog(graded_initially_var), _)) -->
    [ 'the head of a graded_initially rule must name its quantity, e.g. graded_initially(height(C), Q) :- ...' ].
prolog:message(error(qgolog(graded_no_quantity), _)) -->
    [ 'graded declarations need a graded(Quantity, scale(...)) declaration.' ].
