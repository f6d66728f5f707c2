:- module(test_load, []).

/*  Load test of the web API: a server on a free loopback port, POST
    /api/solve requests from 12 client threads at once (60 requests; 300
    with --full), a mix of the paper's Tables 3-5 (checked against the
    paper's final counts) and random small scenarios (checked for the
    documented keys), with both the search and the optimal planner.
    Every answer must be a 200 with the right content.

    Nothing here depends on the speed or the load of the machine: the
    server's limit per request (600 s) and the clients' timeout are far
    above what a request needs (well under a second alone).  The
    throughput is a benchmark figure: bench/bench_web_load.pl.
*/

:- use_module(library(plunit)).
:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(random)).
:- use_module(library(thread)).
:- use_module(library(http/http_open)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/web/server)).
:- use_module(tier).

:- dynamic load_port/1.

load_requests(N) :-
    tier_cases(60, 300, N).
load_clients(12).

%   Limits far above what any request needs, so that a slow or busy
%   machine cannot fail the test.
request_limit(600).

start_load_server :-
    request_limit(Limit),
    web_server_start([port(0), host('127.0.0.1'), workers(8),
                      time_limit(Limit)], Port),
    retractall(load_port(_)),
    assertz(load_port(Port)).

stop_load_server :-
    (   retract(load_port(Port))
    ->  web_server_stop(Port)
    ;   true
    ).

%   paper_run(?Name, ?Body, ?Final): the paper's Tables 3-5.
paper_run(table3, _{initial:[7,2,0,11,6], goal:[small,small,medium,medium,small]},
          [4,3,8,8,3]).
paper_run(table4, _{initial:[12,8,4,9,0], goal:[medium,medium,large,medium,small]},
          [7,7,11,5,3]).
paper_run(table5, _{initial:[5,3,0,7,10], goal:[large,zero,small,small,large]},
          [8,0,3,4,10]).

%   request(+I, -Request): request(Body, Expect) with Expect final(Counts)
%   or keys.
request(_, request(Body, Expect)) :-
    random_member(Planner, [search, optimal]),
    (   random(R), R < 0.5
    ->  random_member(Name, [table3, table4, table5]),
        paper_run(Name, Body0, Final),
        Expect = final(Final)
    ;   random_between(1, 3, N),
        length(Initial, N),
        maplist([C]>>random_between(0, 12, C), Initial),
        length(Goal, N),
        maplist([Q]>>random_member(Q, [zero, small, medium, large]), Goal),
        Body0 = _{initial:Initial, goal:Goal},
        Expect = keys
    ),
    Body = Body0.put(planner, Planner).

solve_keys([initial, observed, goal, scale, model, planner, plan, moves,
            reached, believed, final, failed, achieved, qualities]).

%   post_solve(+Request, -Outcome): ok, or bad(What, Body).
post_solve(request(Body, Expect), Outcome) :-
    load_port(Port),
    request_limit(Limit),
    Timeout is 2 * Limit,
    format(atom(URL), 'http://127.0.0.1:~w/api/solve', [Port]),
    with_output_to(string(Text), json_write_dict(current_output, Body, [width(0)])),
    catch(setup_call_cleanup(
              http_open(URL, In, [ method(post), post(string('application/json', Text)),
                                   status_code(Status), timeout(Timeout) ]),
              json_read_dict(In, Reply, [value_string_as(atom)]),
              close(In)),
          E,
          ( Status = error(E), Reply = none )),
    (   Status \== 200
    ->  Outcome = bad(status(Status, Reply), Body)
    ;   \+ reply_ok(Expect, Reply)
    ->  Outcome = bad(reply(Reply), Body)
    ;   Outcome = ok
    ).

reply_ok(Expect, Reply) :-
    is_dict(Reply),
    solve_keys(Keys),
    forall(member(K, Keys), get_dict(K, Reply, _)),
    length(Reply.plan, Reply.moves),
    (   Expect = final(Final)
    ->  Reply.final == Final
    ;   true
    ).

:- begin_tests(load_web, [ setup(start_load_server), cleanup(stop_load_server) ]).

test(load_concurrent_solves) :-
    set_random(seed(2718)),
    load_requests(N),
    load_clients(Clients),
    numlist(1, N, Is),
    maplist(request, Is, Requests),
    maplist([R, post_solve(R, _)]>>true, Requests, Goals),
    concurrent(Clients, Goals, []),
    maplist([post_solve(_, O), O]>>true, Goals, Outcomes),
    include(\==(ok), Outcomes, Bad),
    length(Bad, NBad),
    forall(( nth1(J, Bad, B), J =< 5 ), format(user_error, "  ~q~n", [B])),
    assertion(NBad =:= 0),
    %   both planners, both kinds of request were drawn
    assertion(forall(member(P, [search, optimal]),
                     ( member(request(Body, _), Requests),
                       get_dict(planner, Body, P) ))),
    assertion(( memberchk(request(_, final(_)), Requests),
                memberchk(request(_, keys), Requests) )).

:- end_tests(load_web).
