/*  Benchmark: throughput of the web API under concurrent load.

    swipl -p library=prolog bench/bench_web_load.pl [REQUESTS [CLIENTS]]

    A server on a free loopback port (8 workers), REQUESTS (default 300)
    POST /api/solve requests from CLIENTS (default 12) client threads at
    once: the paper's Tables 3-5 and random small scenarios (seeded),
    with the search and the optimal planner.  Prints the wall time, the
    requests per second and the slowest answer; it checks nothing (the
    correctness of every answer under load is test/test_load.pl).
*/

:- use_module(library(lists)).
:- use_module(library(apply)).
:- use_module(library(pairs)).
:- use_module(library(readutil)).
:- use_module(library(random)).
:- use_module(library(thread)).
:- use_module(library(http/http_open)).
:- use_module(library(http/json)).
:- use_module(library(qgolog/web/server)).

:- initialization(main, main).

main(Argv) :-
    (   Argv = [NA|Rest], atom_number(NA, N0), integer(N0), N0 > 0
    ->  N = N0
    ;   N = 300, Rest = []
    ),
    (   Rest = [CA|_], atom_number(CA, C0), integer(C0), C0 > 0
    ->  Clients = C0
    ;   Clients = 12
    ),
    web_server_start([port(0), host('127.0.0.1'), workers(8), time_limit(600)], Port),
    set_random(seed(2718)),
    numlist(1, N, Is),
    maplist(request_body, Is, Bodies),
    maplist([B, timed_post(Port, B, _)]>>true, Bodies, Goals),
    get_time(T0),
    concurrent(Clients, Goals, []),
    get_time(T1),
    web_server_stop(Port),
    maplist([timed_post(_, _, S-T), S-T]>>true, Goals, Answers),
    include([S-_]>>(S == 200), Answers, Ok),
    length(Ok, NOk),
    pairs_values(Answers, Times),
    max_list(Times, Slowest),
    Seconds is T1 - T0,
    Rate is N / Seconds,
    format("web API under load: ~w POST /api/solve from ~w clients, 8 workers~n~n", [N, Clients]),
    format("| requests | answered 200 | wall s | requests/s | slowest answer s |~n"),
    format("|---|---|---|---|---|~n"),
    format("| ~w | ~w | ~2f | ~1f | ~2f |~n", [N, NOk, Seconds, Rate, Slowest]).

paper_body(_{initial:[7,2,0,11,6], goal:[small,small,medium,medium,small]}).
paper_body(_{initial:[12,8,4,9,0], goal:[medium,medium,large,medium,small]}).
paper_body(_{initial:[5,3,0,7,10], goal:[large,zero,small,small,large]}).

request_body(_, Body) :-
    random_member(Planner, [search, optimal]),
    (   random(R), R < 0.5
    ->  findall(B, paper_body(B), Bs),
        random_member(Body0, Bs)
    ;   random_between(1, 3, N),
        length(Initial, N),
        maplist([C]>>random_between(0, 12, C), Initial),
        length(Goal, N),
        maplist([Q]>>random_member(Q, [zero, small, medium, large]), Goal),
        Body0 = _{initial:Initial, goal:Goal}
    ),
    Body = Body0.put(planner, Planner).

%   timed_post(+Port, +Body, -Status-Seconds)
timed_post(Port, Body, Status-Seconds) :-
    format(atom(URL), 'http://127.0.0.1:~w/api/solve', [Port]),
    with_output_to(string(Text), json_write_dict(current_output, Body, [width(0)])),
    get_time(T0),
    catch(setup_call_cleanup(
              http_open(URL, In, [ method(post), post(string('application/json', Text)),
                                   status_code(Status0), timeout(1200) ]),
              read_string(In, _, _),
              close(In)),
          E,
          Status0 = error(E)),
    get_time(T1),
    Status = Status0,
    Seconds is T1 - T0.
